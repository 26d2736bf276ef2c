#include "compare/rigid_variant.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "analytic/fourbar.h"
#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

constexpr char kOrigin[] = "rigid variant";

// value of attribute `name` in one tag's text ("" if absent)
std::string Attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const size_t at = tag.find(key);
  if (at == std::string::npos) return "";
  const size_t begin = at + key.size();
  const size_t end = tag.find('"', begin);
  if (end == std::string::npos) return "";
  return tag.substr(begin, end - begin);
}

// the tag with attribute `name` set to `value` (it must exist)
std::string SetAttribute(const std::string& tag, const std::string& name,
                         const std::string& value) {
  const std::string key = " " + name + "=\"";
  const size_t at = tag.find(key);
  if (at == std::string::npos) {
    throw Error(std::string(kOrigin) + ": tag has no '" + name + "': " + tag);
  }
  const size_t begin = at + key.size();
  const size_t end = tag.find('"', begin);
  return tag.substr(0, begin) + value + tag.substr(end);
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() &&
         s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// [begin, end) of the whole line(s) holding [a, b): from the line start
// (leading blanks) to past the newline that ends b's line
void ExpandToLines(const std::string& s, size_t* a, size_t* b) {
  const size_t line = s.rfind('\n', *a);
  *a = line == std::string::npos ? 0 : line + 1;
  const size_t nl = s.find('\n', *b);
  *b = nl == std::string::npos ? s.size() : nl + 1;
}

// end of the element whose start tag begins at `open` (past its "</body>")
size_t MatchingBodyEnd(const std::string& s, size_t open) {
  int depth = 0;
  size_t pos = open;
  while (pos < s.size()) {
    const size_t next_open = s.find("<body", pos);
    const size_t next_close = s.find("</body>", pos);
    if (next_close == std::string::npos) break;
    if (next_open != std::string::npos && next_open < next_close) {
      const size_t tag_end = s.find('>', next_open);
      if (tag_end == std::string::npos) break;
      if (s[tag_end - 1] != '/') ++depth;  // <body .../> has no content
      pos = tag_end + 1;
    } else {
      --depth;
      pos = next_close + 7;
      if (depth == 0) return pos;
    }
  }
  throw Error(std::string(kOrigin) + ": unbalanced <body> at offset " +
              std::to_string(open));
}

// every element `<tag .../>` (one line each) whose text satisfies `pick`,
// removed; returns the removed tags
template <typename Pick>
std::vector<std::string> RemoveEmptyElements(std::string* s,
                                             const std::string& tag,
                                             Pick pick) {
  std::vector<std::string> removed;
  size_t pos = 0;
  while ((pos = s->find("<" + tag + " ", pos)) != std::string::npos) {
    const size_t end = s->find("/>", pos);
    if (end == std::string::npos) break;
    const std::string text = s->substr(pos, end + 2 - pos);
    if (!pick(text)) {
      pos = end + 2;
      continue;
    }
    size_t a = pos, b = end + 2;
    ExpandToLines(*s, &a, &b);
    s->erase(a, b - a);
    removed.push_back(text);
    pos = a;
  }
  return removed;
}

std::vector<double> ParseNumbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the file");
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string RigidVariantXml(const std::string& kubir_xml) {
  std::string s = kubir_xml;

  // the housing blocks (each holds its nut body)
  int housings = 0;
  size_t pos = 0;
  while ((pos = s.find("<body ", pos)) != std::string::npos) {
    const size_t tag_end = s.find('>', pos);
    const std::string tag = s.substr(pos, tag_end + 1 - pos);
    if (!EndsWith(Attribute(tag, "name"), "_housing")) {
      pos = tag_end;
      continue;
    }
    size_t a = pos, b = MatchingBodyEnd(s, pos);
    ExpandToLines(s, &a, &b);
    s.erase(a, b - a);
    ++housings;
    pos = a;
  }

  // the loop closures
  const auto connects =
      RemoveEmptyElements(&s, "connect", [](const std::string& t) {
        return EndsWith(Attribute(t, "name"), "_loop");
      });

  // the four-bar data of each linkage joint
  std::map<std::string, std::vector<double>> fourbar;
  for (const std::string& t :
       RemoveEmptyElements(&s, "numeric", [](const std::string& t) {
         return Attribute(t, "name").rfind("fourbar/", 0) == 0;
       })) {
    fourbar[Attribute(t, "name").substr(8)] =
        ParseNumbers(Attribute(t, "data"));
  }

  // each linkage motor drives its hinge instead of the screw
  int motors = 0;
  pos = 0;
  while ((pos = s.find("<motor ", pos)) != std::string::npos) {
    const size_t end = s.find("/>", pos);
    std::string tag = s.substr(pos, end + 2 - pos);
    const std::string joint = Attribute(tag, "joint");
    if (!EndsWith(joint, "_screw")) {
      pos = end;
      continue;
    }
    const std::string hinge = joint.substr(0, joint.size() - 6);
    const auto fb = fourbar.find(hinge);
    if (fb == fourbar.end() || fb->second.size() != 6) {
      throw Error(std::string(kOrigin) + ": no 6-value 'fourbar/" + hinge +
                  "' for motor on '" + joint + "'");
    }
    const std::vector<double>& v = fb->second;
    const fourbar::Geometry g{v[0], v[1], v[2], v[3]};
    // moment arm at the reference pose q = 0 (beta = beta0)
    const double arm = std::fabs(fourbar::MomentArm(g, v[4]));
    const double gear = ParseNumbers(Attribute(tag, "gear")).at(0) * arm;
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.12g", gear);
    tag = SetAttribute(SetAttribute(tag, "joint", hinge), "gear", buf);
    s.replace(pos, end + 2 - pos, tag);
    ++motors;
    pos += tag.size();
  }

  if (housings == 0 || housings != static_cast<int>(connects.size()) ||
      housings != motors || housings != static_cast<int>(fourbar.size())) {
    throw Error(std::string(kOrigin) + ": expected one housing, connect, " +
                "fourbar numeric and screw motor per linkage; found " +
                std::to_string(housings) + ", " +
                std::to_string(connects.size()) + ", " +
                std::to_string(fourbar.size()) + ", " + std::to_string(motors));
  }
  return s;
}

std::string RigidVariantFromFile(const std::string& path) {
  return RigidVariantXml(ReadTextFile(path));
}

std::string FixedPelvisXml(const std::string& kubir_xml) {
  std::string s = kubir_xml;
  const auto removed = RemoveEmptyElements(
      &s, "freejoint", [](const std::string&) { return true; });
  if (removed.size() != 1) {
    throw Error(std::string(kOrigin) + ": expected one <freejoint>, found " +
                std::to_string(removed.size()));
  }
  return s;
}

}  // namespace kubir
