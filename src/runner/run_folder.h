// A run's output folder: the files are written into a fresh temporary
// folder next to it and land in it only when the run has ended, so a run
// that fails or is interrupted never destroys the previous one.
#ifndef KUBIR_RUNNER_RUN_FOLDER_H_
#define KUBIR_RUNNER_RUN_FOLDER_H_

#include <string>

namespace kubir {

// the run's files, as named in the run folder
inline constexpr const char* kLog = "log.csv";
inline constexpr const char* kLogPartial = "log.csv.partial";
inline constexpr const char* kSummary = "summary.json";
inline constexpr const char* kSummaryPartial = "summary.json.partial";
// the model that ran, self-contained (sim/model_xml.h)
inline constexpr const char* kModelXml = "model.xml";
inline constexpr const char* kModelMjb = "model.mjb";  // the same, exact
// files describing a run: replaced or removed together when a run lands
// (report.html is `kubir report`'s, made from the old run's files)
inline constexpr const char* kRunFiles[] = {
    kLog,      kLogPartial, kSummary,     kSummaryPartial,
    kModelXml, kModelMjb,   "report.html"};

// The folder a run writes into: a fresh temporary folder next to the output
// folder DIR (".<name>.run-XXXXXX"; inside DIR when its parent is not
// writable). Complete() moves the finished files into DIR; Fail() puts the
// failed run's files where they replace no complete run. Throws
// kubir::Error when DIR is empty, not a folder or cannot be made.
class RunFolder {
 public:
  explicit RunFolder(const std::string& dir);
  ~RunFolder();  // removes the temporary folder unless its files moved
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // `file` in the temporary folder
  std::string Temp(const char* file) const { return In(tmp_, file); }
  const std::string& dir() const { return dir_; }

  // log.csv and summary.json of the temporary folder land in DIR, replacing
  // the previous run's files (kRunFiles, and the report/ plots beside a
  // report.html)
  void Complete();
  // log.csv.partial and summary.json of the temporary folder go to DIR, or
  // to DIR.failed when DIR holds a complete run (log.csv and a summary.json
  // with status "completed"); returns the folder they are in
  std::string Fail();

 private:
  static std::string In(const std::string& dir, const char* file) {
    return dir + "/" + file;
  }
  std::string dir_, tmp_;
  bool keep_ = false;
};

// mkdir -p; throws kubir::Error naming the folder
void MakeDirs(const std::string& dir);
// writes `text` to `path` (created or truncated); throws kubir::Error on any
// write error (a full disk included)
void WriteFile(const std::string& path, const std::string& text);
// rename; throws kubir::Error
void Commit(const std::string& from, const std::string& to);
// cuts `path` after its last newline (a row cut by a failed write)
void TrimToLastRow(const std::string& path);

}  // namespace kubir

#endif  // KUBIR_RUNNER_RUN_FOLDER_H_
