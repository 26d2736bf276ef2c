#include "viewer/script.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/error.h"

namespace kubir::viewer {

namespace {

[[noreturn]] void Fail(const std::string& origin, int line,
                       const std::string& what) {
  throw Error(origin + ":" + std::to_string(line) + ": " + what);
}

double Number(const std::string& origin, int line, const std::string& word,
              const char* what) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || *end || !std::isfinite(v))
    Fail(origin, line,
         std::string(what) + " '" + word + "': expected a number");
  return v;
}

}  // namespace

std::vector<ScriptEvent> ParseScript(const std::string& text,
                                     const std::string& origin) {
  std::vector<ScriptEvent> out;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  // a script longer than the longest run is a mistake [s]
  constexpr double kMaxTime = 3600;
  while (std::getline(in, raw)) {
    ++line;
    const size_t hash = raw.find('#');
    if (hash != std::string::npos) raw.resize(hash);
    std::istringstream ws(raw);
    std::vector<std::string> w;
    for (std::string x; ws >> x;) w.push_back(x);
    if (w.empty()) continue;
    ScriptEvent e;
    e.line = line;
    e.t = Number(origin, line, w[0], "time");
    if (e.t < 0 || e.t > kMaxTime)
      Fail(origin, line, "time '" + w[0] + "': expected 0 ... 3600 s");
    if (!out.empty() && e.t < out.back().t)
      Fail(origin, line, "time '" + w[0] + "': earlier than the line before");
    if (w.size() < 2) Fail(origin, line, "an event after the time expected");
    const std::string& ev = w[1];
    const size_t args = w.size() - 2;
    if (ev == "key") {
      e.kind = ScriptEvent::Kind::kKey;
      if (args < 1 || args > 2)
        Fail(origin, line, "key: expected NAME [shift]");
      e.key = KeyFromName(w[2]);
      if (e.key == Key::kNone)
        Fail(origin, line, "key '" + w[2] + "': unknown");
      if (args == 2) {
        if (w[3] != "shift")
          Fail(origin, line, "key '" + w[3] + "': expected 'shift' or nothing");
        e.shift = true;
      }
    } else if (ev == "drag" || ev == "twist") {
      e.kind =
          ev == "drag" ? ScriptEvent::Kind::kDrag : ScriptEvent::Kind::kTwist;
      if (args != 4) Fail(origin, line, ev + ": expected BODY DX DY DZ");
      e.body = w[2];
      // 2 m / 3 rad: the most a mouse pulls on the screen
      const double limit = ev == "drag" ? 2 : 3;
      for (int k = 0; k < 3; ++k) {
        e.offset[k] = Number(origin, line, w[3 + k], "offset");
        if (std::fabs(e.offset[k]) > limit)
          Fail(origin, line,
               "offset '" + w[3 + k] + "': at most " +
                   std::to_string(static_cast<int>(limit)));
      }
    } else if (ev == "release" || ev == "quit") {
      e.kind =
          ev == "quit" ? ScriptEvent::Kind::kQuit : ScriptEvent::Kind::kRelease;
      if (args != 0) Fail(origin, line, ev + ": expected nothing after it");
    } else if (ev == "screenshot") {
      e.kind = ScriptEvent::Kind::kScreenshot;
      if (args != 1) Fail(origin, line, "screenshot: expected FILE.png");
      e.file = w[2];
      if (e.file.size() < 5 || e.file.compare(e.file.size() - 4, 4, ".png"))
        Fail(origin, line, "screenshot '" + e.file + "': expected a .png name");
    } else {
      Fail(origin, line,
           "event '" + ev +
               "': unknown (key, drag, twist, release, screenshot, quit)");
    }
    out.push_back(e);
  }
  return out;
}

std::vector<ScriptEvent> LoadScript(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("kubir view --script '" + path + "': cannot read it");
  std::ostringstream s;
  s << f.rdbuf();
  return ParseScript(s.str(), path);
}

const ScriptEvent* ScriptPlayer::Next(double t) {
  if (next_ < events_.size() && events_[next_].t <= t) return &events_[next_++];
  return nullptr;
}

}  // namespace kubir::viewer
