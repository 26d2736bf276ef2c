// Issue 26: no text from data runs as a command. Folder names, sweep names
// and sweep values chosen by a hostile user (quotes, `;`, backticks, `$()`,
// line breaks, every printable ASCII character, names gnuplot would read as
// a pipe) go through `kubir run`, `report`, `render`, `thesis`, `sweep` and
// the Slurm job script; nothing named PWNED may appear, and every output
// must be complete. Values that cannot be written safely into a job script
// are refused before anything is written.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "report/plot.h"
#include "sim/mujoco_handles.h"
#include "sim/process.h"
#include "sweep/slurm.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using kubir::testing::Exists;
using kubir::testing::ReadFile;

// every printable ASCII character but '/', which no file name may hold
std::string EveryPrintable() {
  std::string s;
  for (char c = ' '; c <= '~'; ++c)
    if (c != '/') s += c;
  return s;
}

// the names of the issue, and what gnuplot would read as a command
const std::vector<std::string>& HostileNames() {
  static const std::vector<std::string> names = {
      "kim's run",
      "x';touch PWNED;'y",
      "a`touch PWNED`b$(touch PWNED)\"c\\d@e",
      "line\nbreak`touch PWNED`",
      "<touch PWNED",
      "|touch PWNED",
      EveryPrintable(),
  };
  return names;
}

struct Ran {
  int code = -1;
  std::string out;
};

// the built kubir with these arguments, in folder `cwd`, with `env`
// (NAME=value) added to its environment: no shell between
Ran Kubir(const std::vector<std::string>& args, const std::string& cwd,
          const std::vector<std::string>& env = {}) {
  std::vector<std::string> argv;
  if (!env.empty()) argv.push_back("/usr/bin/env");
  argv.insert(argv.end(), env.begin(), env.end());
  argv.push_back(std::string(KUBIR_BINARY_DIR) + "/kubir");
  argv.insert(argv.end(), args.begin(), args.end());
  Ran r;
  const kubir::ProcessEnd end = kubir::RunCapture(argv, &r.out, cwd);
  r.code = end.exit_code;
  return r;
}

// a fresh scratch folder of this process (ctest runs tests in parallel)
std::string Scratch(const std::string& test) {
  const std::string dir = kubir::testing::TestOutDir(
      "security_test_out", std::to_string(getpid()) + "_" + test);
  fs::create_directories(dir);
  return dir;
}

// no file or folder called exactly PWNED under `dir`
void ExpectNotPwned(const std::string& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().filename().string(), "PWNED") << e.path();
  EXPECT_FALSE(Exists("PWNED")) << "in the test's own folder";
}

void ExpectPng(const std::string& path) {
  const std::string img = ReadFile(path);
  ASSERT_GT(img.size(), 1000u) << path;
  EXPECT_EQ(img.substr(1, 3), "PNG") << path;
}

// run, report and render in folders named as an attacker would name them
// (relative names: `<cmd` and `|cmd` are what gnuplot would run)
TEST(SecurityCli, HostileFolderNamesForRunReportAndRender) {
  const std::string dir = Scratch("folders");
  for (const std::string& name : HostileNames()) {
    SCOPED_TRACE(name);
    const Ran run =
        Kubir({"run", "stand", "--duration", "0.3", "--out", name}, dir);
    ASSERT_EQ(run.code, 0) << run.out;
    const std::string folder = dir + "/" + name;
    EXPECT_NE(ReadFile(folder + "/summary.json").find("\"completed\""),
              std::string::npos);
    const Ran rep = Kubir({"report", name}, dir);
    ASSERT_EQ(rep.code, 0) << rep.out;
    EXPECT_NE(ReadFile(folder + "/report.html").find("</html>"),
              std::string::npos);
    for (const char* png : {"path.png", "rated_ratio.png"})
      ExpectPng(folder + "/report/" + png);
    const Ran ren = Kubir({"render", name, "--size", "64x48", "--png", "t=0.1",
                           name + "/still.png"},
                          dir);
    ASSERT_EQ(ren.code, 0) << ren.out;
    EXPECT_EQ(ReadFile(folder + "/still.png").substr(1, 3), "PNG");
    const Ran vid = Kubir(
        {"render", name, "--size", "64x48", "--video", name + "/v.mp4"}, dir);
    ASSERT_EQ(vid.code, 0) << vid.out;
    EXPECT_NE(ReadFile(folder + "/v.mp4").find("ftyp"), std::string::npos);
    // --frames: a folder name with '%' is no image2 pattern
    const Ran frames = Kubir(
        {"render", name, "--size", "64x48", "--frames", name + "/frames"}, dir);
    ASSERT_EQ(frames.code, 0) << frames.out;
    EXPECT_EQ(ReadFile(folder + "/frames/frame_000000.png").substr(1, 3),
              "PNG");
  }
  ExpectNotPwned(dir);
}

// thesis: its page and plot data in a folder of every printable character
TEST(SecurityCli, HostileFolderNameForThesis) {
  const std::string dir = Scratch("thesis");
  const std::string name = EveryPrintable() + "`touch PWNED`";
  const Ran r = Kubir({"thesis", "--out", name}, dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(ReadFile(dir + "/" + name + "/thesis.html").find("</html>"),
            std::string::npos);
  ExpectNotPwned(dir);
}

// a sweep file in a hostile folder, a hostile `name:`, text values with a
// backtick, `$()`, quotes and a line break, and its report's heat map
TEST(SecurityCli, HostileSweepNamesValuesAndReport) {
  const std::string dir = Scratch("sweep");
  const std::string folder = "kim's `touch PWNED` $(touch PWNED)";
  fs::create_directories(dir + "/" + folder);
  const std::string file = folder + "/s'w`touch PWNED`.yaml";
  std::ofstream(dir + "/" + file)
      << "name: \"x';touch PWNED;'y `touch PWNED` $(touch PWNED)\"\n"
         "base: stand\n"
         "set: {duration: 0.2}\n"
         "axes:\n"
         "  - path: name\n"
         "    values: [\"a`touch PWNED`\", \"b'$(touch PWNED)'\\\\\", "
         "\"c\\nd@e\"]\n"
         "  - path: fall.pelvis_min_height\n"
         "    values: [0.5, 1.5]\n";
  const std::string out = folder + "/out" + EveryPrintable();
  const Ran s = Kubir({"sweep", file, "--out", out, "--jobs", "2"}, dir);
  ASSERT_EQ(s.code, 0) << s.out;
  const std::string table = ReadFile(dir + "/" + out + "/sweep.csv");
  EXPECT_NE(table.find("a`touch PWNED`"), std::string::npos) << table;
  const Ran r = Kubir({"report", out}, dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(ReadFile(dir + "/" + out + "/report.html").find("</html>"),
            std::string::npos);
  ExpectPng(dir + "/" + out + "/report/heat01.png");
  // the tics of the heat map: each value once, as an escaped string
  const std::string gp = ReadFile(dir + "/" + out + "/report/plots.gp");
  EXPECT_EQ(gp.find('`'), std::string::npos) << gp;
  EXPECT_EQ(gp.find("$("), std::string::npos) << gp;
  ExpectNotPwned(dir);
}

// kubir optimize and its report with an attacker's names: the file's
// folder and name, the optimisation's `name`, a choice's values (written
// into the generations' sweep files, history.csv and the gnuplot script)
TEST(SecurityCli, HostileOptimizeNamesValuesAndReport) {
  const std::string dir = Scratch("optimize");
  const std::string folder = "kim's `touch PWNED` $(touch PWNED)";
  fs::create_directories(dir + "/" + folder);
  const std::string file = folder + "/o'p`touch PWNED`.yaml";
  std::ofstream(dir + "/" + file)
      << "name: \"x';touch PWNED;'y `touch PWNED` $(touch PWNED)\"\n"
         "base: stand\n"
         "set: {duration: 0.1}\n"
         "variables:\n"
         "  - path: name\n"
         "    choice: [\"a`touch PWNED`\", \"b'$(touch PWNED)'\\\\\"]\n"
         "  - path: fall.pelvis_min_height\n"
         "    min: 0.1\n"
         "    max: 0.2\n"
         "objective: {key: distance_forward_m, goal: max}\n"
         "algorithm: {name: gaco, population: 2, generations: 1}\n";
  const std::string out = folder + "/out" + EveryPrintable();
  const Ran o = Kubir({"optimize", file, "--out", out, "--jobs", "2"}, dir);
  ASSERT_EQ(o.code, 0) << o.out;
  const std::string history = ReadFile(dir + "/" + out + "/history.csv");
  EXPECT_NE(history.find("$(touch PWNED)"), std::string::npos) << history;
  const Ran r = Kubir({"report", out}, dir);
  ASSERT_EQ(r.code, 0) << r.out;
  ExpectPng(dir + "/" + out + "/report/convergence.png");
  const std::string gp = ReadFile(dir + "/" + out + "/report/plots.gp");
  EXPECT_EQ(gp.find('`'), std::string::npos) << gp;
  EXPECT_EQ(gp.find("$("), std::string::npos) << gp;
  ExpectNotPwned(dir);
}

// the one escaping function: nothing gnuplot reads as syntax survives
TEST(SecurityCli, GnuplotStringEscapesEverySpecialCharacter) {
  const std::string all = EveryPrintable() + "/\n\r\t\x01\x7f" + "é";
  const std::string q = kubir::report::GnuplotString(all);
  ASSERT_GE(q.size(), 2u);
  EXPECT_EQ(q.front(), '"');
  EXPECT_EQ(q.back(), '"');
  const std::string inner = q.substr(1, q.size() - 2);
  for (const char c : std::string("\"'`$@;#\n\r\t\x01\x7f"))
    EXPECT_EQ(inner.find(c), std::string::npos) << static_cast<int>(c);
  // a backslash only ever starts a three-digit octal escape
  for (size_t i = inner.find('\\'); i != std::string::npos;
       i = inner.find('\\', i + 4)) {
    ASSERT_LE(i + 3, inner.size() - 1);
    for (size_t k = 1; k <= 3; ++k)
      EXPECT_TRUE(inner[i + k] >= '0' && inner[i + k] <= '7') << inner;
  }
  EXPECT_NE(inner.find("é"), std::string::npos);  // UTF-8 passes as it is
  EXPECT_THROW(kubir::report::GnuplotString(std::string("a\0b", 3)),
               kubir::Error);
  // names gnuplot would run: always ./ in front of a relative one
  EXPECT_EQ(kubir::report::GnuplotFile("<touch x"),
            kubir::report::GnuplotString("./<touch x"));
  EXPECT_EQ(kubir::report::GnuplotFile("/a/b"),
            kubir::report::GnuplotString("/a/b"));
}

// the gnuplot text is what gnuplot reads back: printed by gnuplot itself
TEST(SecurityCli, GnuplotReadsTheEscapedTextBackExactly) {
  if (kubir::FindOnPath("gnuplot").empty()) GTEST_SKIP() << "no gnuplot";
  const std::string dir = Scratch("gnuplot");
  const std::string text = EveryPrintable() + "\nnext`touch PWNED`line";
  std::ofstream(dir + "/t.gp")
      << "set print " << kubir::report::GnuplotFile(dir + "/printed.txt")
      << "\nprint " << kubir::report::GnuplotString(text) << "\n";
  std::string out;
  const kubir::ProcessEnd end =
      kubir::RunCapture({"gnuplot", dir + "/t.gp"}, &out, dir);
  ASSERT_TRUE(end.ok()) << out;
  EXPECT_EQ(ReadFile(dir + "/printed.txt"), text + "\n");
  ExpectNotPwned(dir);
}

// the job script: run by bash, its exec line gives kubir exactly the
// arguments meant, whatever the folder and file names hold
TEST(SecurityCli, SlurmScriptPassesHostileNamesAsTheyAre) {
  const std::string dir = Scratch("slurm");
  const std::string folder = dir + "/" + EveryPrintable();
  fs::create_directories(folder);
  // a stand-in for kubir that prints its arguments, NUL-separated
  const std::string exe = folder + "/kubir`touch PWNED`";
  std::ofstream(exe) << "#!/bin/sh\nfor a; do printf '%s\\0' \"$a\"; done\n";
  fs::permissions(exe, fs::perms::owner_all);
  const std::string sweep_file = folder + "/s'; touch PWNED; '.yaml";
  kubir::SlurmOptions opt;
  opt.partition = "debug";
  opt.time = "10:00";
  const std::string script_text = kubir::SlurmScript(
      EveryPrintable(), exe, sweep_file, folder, {0, 2}, opt);
  // every #SBATCH line before the first command; names only of [-._A-Za-z0-9]
  bool in_header = true;
  int sbatch_lines = 0;
  std::istringstream lines(script_text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("#SBATCH ", 0) == 0) {
      EXPECT_TRUE(in_header) << line;
      ++sbatch_lines;
      if (line.rfind("#SBATCH --job-name=", 0) == 0) {
        EXPECT_EQ(line.find_first_not_of(
                      "-._abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                      "0123456789",
                      19),
                  std::string::npos)
            << line;
      }
    } else if (!line.empty() && line[0] != '#') {
      in_header = false;
    }
  }
  EXPECT_EQ(sbatch_lines, 7) << script_text;
  EXPECT_NE(script_text.find("#SBATCH --array=0,2\n"), std::string::npos);
  EXPECT_NE(script_text.find("#SBATCH --output=slurm/task_%a.out\n"),
            std::string::npos);
  const std::string script = folder + "/sweep.sbatch";
  std::ofstream(script) << script_text;
  setenv("SLURM_ARRAY_TASK_ID", "2", 1);
  std::string out;
  const kubir::ProcessEnd end = kubir::RunCapture({"bash", script}, &out, dir);
  unsetenv("SLURM_ARRAY_TASK_ID");
  ASSERT_TRUE(end.ok()) << out;
  const std::string want = std::string("sweep") + '\0' + sweep_file + '\0' +
                           "--out" + '\0' + folder + '\0' + "--task" + '\0' +
                           "2" + '\0';
  EXPECT_EQ(out, want);
  ExpectNotPwned(dir);
}

// what cannot be written into a job script is refused, naming it
TEST(SecurityCli, SlurmRefusesControlCharacters) {
  for (const std::string& bad :
       {std::string("a\nb"), std::string("a\rb"), std::string("a\tb"),
        std::string("a\0b", 3), std::string("a\x7f")}) {
    SCOPED_TRACE(static_cast<int>(bad[1]));
    kubir::SlurmOptions opt;
    EXPECT_THROW(kubir::SlurmScript(bad, "/k", "/f", "/d", {0}, opt),
                 kubir::Error);
    EXPECT_THROW(kubir::SlurmScript("n", "/k", "/f", "/d" + bad, {0}, opt),
                 kubir::Error);
    opt.partition = "debug" + bad;
    EXPECT_THROW(kubir::CheckSlurmOptions(opt), kubir::Error);
    opt.partition = "";
    opt.time = "10:00" + bad;
    EXPECT_THROW(kubir::CheckSlurmOptions(opt), kubir::Error);
  }
  kubir::SlurmOptions opt;
  opt.partition = "debug --array=0";
  try {
    kubir::CheckSlurmOptions(opt);
    FAIL() << "a space in --partition";
  } catch (const kubir::Error& e) {
    EXPECT_NE(std::string(e.what()).find("--partition 'debug --array=0'"),
              std::string::npos)
        << e.what();
  }
}

// on the command line: one error naming the option or file:line:key, before
// any folder or script is written
TEST(SecurityCli, SweepRefusesUnsafeSlurmValuesBeforeWriting) {
  const std::string dir = Scratch("slurm_refuse");
  std::ofstream(dir + "/ok.yaml")
      << "base: stand\nset: {duration: 0.2}\naxes:\n  - path: seed\n"
         "    values: [1, 2]\n";
  std::ofstream(dir + "/nl.yaml")
      << "name: \"a\\n#SBATCH --array=0-99999\"\nbase: stand\naxes:\n"
         "  - path: seed\n    values: [1]\n";
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const Case cases[] = {
      {{"sweep", "ok.yaml", "--out", "o1", "--slurm", "--partition",
        "debug\n#SBATCH --output=/etc/x"},
       "--partition"},
      {{"sweep", "ok.yaml", "--out", "o2", "--slurm", "--time",
        "10:00\ntouch PWNED"},
       "--time"},
      {{"sweep", "ok.yaml", "--out", "o3\ntouch PWNED", "--slurm"}, "--out"},
      {{"sweep", "nl.yaml", "--out", "o4", "--slurm"},
       "nl.yaml:1: 'name': holds a control character"},
      {{"sweep", "nl.yaml", "--out", "o5"},
       "nl.yaml:1: 'name': holds a control character"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expect);
    const Ran r = Kubir(c.args, dir);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << r.out;
    EXPECT_EQ(kubir::testing::CountLines(r.out), 1) << r.out;
    EXPECT_FALSE(Exists(dir + "/" + c.args[3])) << "folder written";
  }
  ExpectNotPwned(dir);
}

// ------------------------------ robustness -------------------------------

// SIGINT and SIGTERM while gnuplot runs: handed on to it, it is reaped,
// the report exits non-zero and leaves no report.html (a stand-in gnuplot
// that waits, so the signal surely comes while it runs)
TEST(SecurityCli, SignalsDuringReportStopGnuplotAndLeaveNoPage) {
  const std::string dir = Scratch("report_signal");
  ASSERT_EQ(
      Kubir({"run", "stand", "--duration", "0.2", "--out", "r"}, dir).code, 0);
  fs::create_directories(dir + "/bin");
  const std::string pid_file = dir + "/gnuplot.pid";
  std::ofstream(dir + "/bin/gnuplot")
      << "#!/bin/sh\necho $$ > '" << pid_file << "'\nexec sleep 600\n";
  fs::permissions(dir + "/bin/gnuplot", fs::perms::owner_all);
  const std::string path = std::getenv("PATH");
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE(sig);
    fs::remove(pid_file);
    setenv("PATH", (dir + "/bin:" + path).c_str(), 1);
    kubir::ProcessIo io;
    io.stdout_path = dir + "/report.out";
    io.stderr_to_stdout = true;
    io.cwd = dir;
    const pid_t pid = kubir::StartProcess(
        {std::string(KUBIR_BINARY_DIR) + "/kubir", "report", "r"}, io);
    setenv("PATH", path.c_str(), 1);
    // polls (10 ms) until the stand-in has written its pid
    std::string gp;
    for (int i = 0; i < 6000 && gp.empty(); ++i) {
      gp = ReadFile(pid_file);
      if (gp.empty()) usleep(10000);
    }
    ASSERT_FALSE(gp.empty()) << ReadFile(dir + "/report.out");
    const pid_t gnuplot = std::atoi(gp.c_str());
    ASSERT_EQ(kill(pid, sig), 0);
    const kubir::ProcessEnd end = kubir::WaitProcess(pid);
    EXPECT_EQ(end.exit_code, 1) << ReadFile(dir + "/report.out");
    EXPECT_NE(ReadFile(dir + "/report.out").find("interrupted by"),
              std::string::npos)
        << ReadFile(dir + "/report.out");
    // reaped by kubir (no zombie, no orphan): polls (10 ms) while it exists
    bool gone = false;
    for (int i = 0; i < 6000 && !gone; ++i) {
      gone = kill(gnuplot, 0) != 0;
      if (!gone) usleep(10000);
    }
    EXPECT_TRUE(gone) << "gnuplot " << gnuplot << " still runs";
    EXPECT_FALSE(Exists(dir + "/r/report.html"));
  }
}

// render: a model.mjb of another run (other nq, other terrain) and a NaN
// camera are refused with the reason
TEST(SecurityCli, RenderRefusesAnotherRunsModelAndANanCamera) {
  const std::string dir = Scratch("render");
  ASSERT_EQ(
      Kubir({"run", "stand", "--duration", "0.2", "--out", "stand"}, dir).code,
      0);
  ASSERT_EQ(
      Kubir({"run", "stairs_up_ideal", "--duration", "0.2", "--out", "stairs"},
            dir)
          .code,
      0);
  const std::vector<std::string> png = {"--size", "64x48", "--png", "t=0.1",
                                        "x.png"};
  auto render = [&](const std::string& run,
                    const std::vector<std::string>& more) {
    std::vector<std::string> a = {"render", run};
    a.insert(a.end(), more.begin(), more.end());
    return Kubir(a, dir);
  };
  // the stairs' model beside the flat run's log: same nq, other terrain
  fs::copy("" + dir + "/stand", dir + "/mixed", fs::copy_options::recursive);
  fs::copy_file(dir + "/stairs/model.mjb", dir + "/mixed/model.mjb",
                fs::copy_options::overwrite_existing);
  Ran r = render("mixed", png);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("terrain boxes"), std::string::npos) << r.out;
  // a pendulum's model: other nq and nv
  fs::copy("" + dir + "/stand", dir + "/pendulum", fs::copy_options::recursive);
  {
    kubir::ModelPtr m =
        kubir::LoadModel(std::string(KUBIR_TEST_DIR) + "/plugins/pendulum.xml");
    mj_saveModel(m.get(), (dir + "/pendulum/model.mjb").c_str(), nullptr, 0);
  }
  r = render("pendulum", png);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("is not the one of the log"), std::string::npos)
      << r.out;
  EXPECT_FALSE(Exists(dir + "/x.png"));
  // the run's own model renders
  r = render("stand", png);
  EXPECT_EQ(r.code, 0) << r.out;
  for (const char* cam :
       {"free:nan,-20,3", "free:135,nan,3", "free:135,-20,inf"}) {
    SCOPED_TRACE(cam);
    std::vector<std::string> a = {"--camera", cam};
    a.insert(a.end(), png.begin(), png.end());
    r = render("stand", a);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("is not a finite number"), std::string::npos) << r.out;
  }
}

// a robot thrown far into the air has fallen (it is not "not fallen"); a
// push on `world` is refused when the scenario is read
TEST(SecurityCli, AThrownRobotFellAndAPushOnWorldIsRefused) {
  const std::string dir = Scratch("thrown");
  const std::string stand =
      ReadFile(std::string(KUBIR_SOURCE_DIR) + "/scenarios/stand.yaml");
  // 5 kN up for 0.5 s on 92 kg: some 40 m/s^2 upward, metres in the air
  std::ofstream(dir + "/thrown.yaml")
      << stand
      << "disturbances:\n  - {body: pelvis, force: [0, 0, 5000], start: 0.1, "
         "duration: 0.5}\n";
  Ran r = Kubir({"run", "thrown.yaml", "--duration", "1", "--out", "t"}, dir);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string sum = ReadFile(dir + "/t/summary.json");
  EXPECT_NE(sum.find("\"fell\": true"), std::string::npos) << sum;
  EXPECT_NE(sum.find("thrown into the air"), std::string::npos) << sum;
  std::ofstream(dir + "/world.yaml")
      << stand
      << "disturbances:\n  - {body: world, force: [50, 0, 0], start: 0.1, "
         "duration: 0.5}\n";
  r = Kubir({"run", "world.yaml", "--out", "w"}, dir);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("world.yaml:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'disturbances[0].body'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'world' cannot be pushed"), std::string::npos) << r.out;
  EXPECT_FALSE(Exists(dir + "/w"));
}

// thesis --walk of a run with model_overrides: refused, saying why
TEST(SecurityCli, ThesisRefusesAWalkWithModelOverrides) {
  const std::string dir = Scratch("thesis_overrides");
  std::ofstream(dir + "/o.yaml")
      << ReadFile(std::string(KUBIR_SOURCE_DIR) + "/scenarios/stand.yaml")
      << "model_overrides: {body_mass_scale: 1.1}\n";
  ASSERT_EQ(
      Kubir({"run", "o.yaml", "--duration", "0.2", "--out", "o"}, dir).code, 0);
  const Ran r = Kubir({"thesis", "--out", "th", "--walk", "o"}, dir);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("--walk 'o': the run's model was changed by "
                       "model_overrides"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(Exists(dir + "/th/thesis.html"));
}

// a NUL escape in a scenario value: refused with file and line, not cut
TEST(SecurityCli, NulEscapesInScenarioValuesAreRefused) {
  const std::string dir = Scratch("nul");
  const std::string stand =
      ReadFile(std::string(KUBIR_SOURCE_DIR) + "/scenarios/stand.yaml");
  for (const char* esc : {"\\0", "\\x00", "\\u0000"}) {
    SCOPED_TRACE(esc);
    std::ofstream(dir + "/n.yaml")
        << stand << "description: \"cut" << esc << "here\"\n";
    const Ran r = Kubir({"run", "n.yaml", "--out", "n"}, dir);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("n.yaml:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("holds a NUL character"), std::string::npos) << r.out;
  }
}

// kubir bench makes its run folders in $TMPDIR (here a folder of this test's
// alone: other tests bench at the same time) and leaves none behind; a
// TMPDIR it cannot write is one error naming it
TEST(SecurityCli, BenchLeavesNoTemporaryFolders) {
  const std::string dir = Scratch("bench");
  const std::string tmp = dir + "/tmp";
  fs::create_directories(tmp);
  auto bench = [&](const std::string& tmpdir) {
    return Kubir({"bench", "stand", "--duration", "0.05", "--repeats", "1",
                  "--no-render"},
                 dir, {"TMPDIR=" + tmpdir});
  };
  const Ran r = bench(tmp);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::is_empty(tmp)) << fs::directory_iterator(tmp)->path();
  const Ran missing = bench(dir + "/missing");
  EXPECT_EQ(missing.code, 1) << missing.out;
  EXPECT_NE(missing.out.find("cannot create a temporary folder in '" + dir +
                             "/missing' (TMPDIR)"),
            std::string::npos)
      << missing.out;
}

// the bare replay's mj_step and the runner's mj_step1 + mj_step2 from the
// same recorded state end apart by round-off only (1.6e-15 m measured on
// walk_forward), a replay that left the trajectory by far more [m]
constexpr double kReplayRoundOff = 1e-12;

// kubir bench --interleave: the runner and the bare replay in turns step the
// same trajectory (the replay starts each step from the run's own state);
// a negative turn is refused
TEST(SecurityCli, BenchInterleavedReplaysTheRunsTrajectory) {
  const Ran r = Kubir({"bench", "walk_forward", "--duration", "0.2",
                       "--repeats", "1", "--no-render", "--interleave", "50"},
                      Scratch("bench_interleave"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("200 steps, best of 1 (interleaved, turns of 50 steps)"),
            std::string::npos)
      << r.out;
  const size_t at = r.out.find("replay drift");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double drift = std::stod(r.out.substr(at + 12));
  EXPECT_LT(drift, kReplayRoundOff) << r.out;
  const Ran bad = Kubir({"bench", "stand", "--interleave", "-1", "--no-render"},
                        Scratch("bench_interleave_bad"));
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.out.find("--interleave"), std::string::npos) << bad.out;
}

}  // namespace
