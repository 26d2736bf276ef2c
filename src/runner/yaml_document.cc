#include "runner/yaml_document.h"

#include <yaml-cpp/eventhandler.h>

#include <sstream>
#include <vector>

#include "sim/error.h"

namespace kubir {
namespace {

// counts documents and keeps where the last one's content starts (its
// first node; the document marker when it is empty)
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark last_start;

  void OnDocumentStart(const YAML::Mark& mark) override {
    ++documents;
    last_start = mark;
    first_node_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&,
                       YAML::anchor_t, YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnMapEnd() override {}

 private:
  void Node(const YAML::Mark& mark) {
    if (first_node_) last_start = mark;
    first_node_ = false;
  }
  bool first_node_ = false;
};

std::string At(const std::string& origin, int line) {
  return origin + ":" + std::to_string(line + 1) + ": ";
}

// deeper than any scenario or sweep file nests (they nest 5 levels)
constexpr int kMaxDepth = 64;
// more nodes than a file of this size holds unless aliases multiply them
constexpr long kMaxNodes = 100000;

// Aliases make the document a graph: a node that holds itself (an alias
// inside its own anchor) would send every walk over it round forever, and
// aliases of aliases can multiply a small file into a huge tree. Both are
// refused, as is nesting past kMaxDepth.
class TreeCheck {
 public:
  explicit TreeCheck(const std::string& origin) : origin_(origin) {}
  void Walk(const YAML::Node& n) {
    if (++nodes_ > kMaxNodes) {
      throw Error(At(origin_, n.Mark().line) + "more than " +
                  std::to_string(kMaxNodes) +
                  " values (aliases repeating aliases?)");
    }
    for (const YAML::Node& up : path_) {
      if (up.is(n)) {
        throw Error(At(origin_, n.Mark().line) +
                    "a value that contains itself (an alias inside its own "
                    "anchor)");
      }
    }
    if (static_cast<int>(path_.size()) >= kMaxDepth) {
      throw Error(At(origin_, n.Mark().line) + "nested deeper than " +
                  std::to_string(kMaxDepth) + " levels");
    }
    // an escape ("\0", "\x00", "\u0000") can put a NUL in a value: it
    // would cut the value wherever it is read as a C string
    if (n.IsScalar() && n.Scalar().find('\0') != std::string::npos) {
      const std::string& v = n.Scalar();
      throw Error(At(origin_, n.Mark().line) + "the value '" +
                  v.substr(0, v.find('\0')) +
                  "\\0...' holds a NUL character (an escape such as \\0): "
                  "no value may");
    }
    if (!n.IsMap() && !n.IsSequence()) return;
    path_.push_back(n);
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (n.IsMap()) {
        Walk(it->first);
        Walk(it->second);
      } else {
        Walk(*it);
      }
    }
    path_.pop_back();
  }

 private:
  const std::string& origin_;
  std::vector<YAML::Node> path_;
  long nodes_ = 0;
};

}  // namespace

void CheckText(const std::string& text, const std::string& origin) {
  int line = 1;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') ++line;
    if (c == 0) {
      throw Error(origin + ":" + std::to_string(line) +
                  ": a NUL byte (not a text file?)");
    }
    // the length of a UTF-8 sequence from its first byte, 0 if invalid
    const int len = c < 0x80                ? 1
                    : c >= 0xc2 && c < 0xe0 ? 2
                    : c >= 0xe0 && c < 0xf0 ? 3
                    : c >= 0xf0 && c < 0xf5 ? 4
                                            : 0;
    bool ok = len > 0 && i + len <= text.size();
    for (int k = 1; ok && k < len; ++k)
      ok = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if (ok && len == 3) {  // no overlong forms, no surrogates
      const unsigned char c1 = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xe0 && c1 < 0xa0) && !(c == 0xed && c1 >= 0xa0);
    }
    if (ok && len == 4) {  // no overlong forms, nothing past U+10FFFF
      const unsigned char c1 = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xf0 && c1 < 0x90) && !(c == 0xf4 && c1 >= 0x90);
    }
    if (!ok) {
      throw Error(origin + ":" + std::to_string(line) +
                  ": not valid UTF-8 (byte " + std::to_string(i) + ")");
    }
    i += len;
  }
}

YAML::Node LoadYamlDocument(const std::string& text, const std::string& origin,
                            const std::string& what) {
  CheckText(text, origin);
  YAML::Node root;
  try {
    root = YAML::Load(text);
    // an empty first document is the caller's error to name (it expects a
    // map); yaml-cpp's endless run of empty documents (issue 1040) is one
    if (!root || root.IsNull()) return root;
    TreeCheck(origin).Walk(root);
    // at most two documents are asked for: the second is the error
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    for (int i = 0; i < 2 && parser.HandleNextDocument(counter); ++i) {
    }
    if (counter.documents > 1) {
      throw Error(At(origin, counter.last_start.line) +
                  "a second YAML document: " + what + " holds one");
    }
  } catch (const YAML::Exception& e) {
    throw Error(At(origin, e.mark.line) + "not valid YAML: " + e.msg);
  }
  return root;
}

}  // namespace kubir
