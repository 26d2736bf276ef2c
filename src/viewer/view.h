// kubir view: the live window on a scenario (a session, session.h) and the
// replay of a finished run folder; keys and mouse in docs/VIEWER.md.
#ifndef KUBIR_VIEWER_VIEW_H_
#define KUBIR_VIEWER_VIEW_H_

#include <string>

namespace kubir::viewer {

struct ViewOptions {
  std::string target;  // a scenario (name or file) or a run folder
  std::string out_dir = "runs/view";  // the live session's run folder
  std::string script;                 // --script FILE (live only)
  double duration = -1;               // live: -1 = the scenario's [s]
  int width = 1280, height = 720;
};

// true when `path` is a folder holding summary.json (a run to replay)
bool IsRunFolder(const std::string& path);

// Opens the window and runs until it is closed (Esc), the script quits or
// (with a script) the session ends. Throws kubir::Error on bad input, no
// display or a failed session run. Returns the exit status.
int RunView(const ViewOptions& options);

}  // namespace kubir::viewer

#endif  // KUBIR_VIEWER_VIEW_H_
