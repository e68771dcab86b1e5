// `mrtsltp check`: one `ok:` line per good file on stdout, one error line per bad one on stderr,
// exit 0 when all are good and 2 otherwise; a folder checks its *.yaml files in name order.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace mrtsltp::sim {
namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ScenarioCheckCommand : public ScenarioDirectory {
 protected:
  void SetUp() override {
    ScenarioDirectory::SetUp();
    // sim_tests does not depend on the CLI target; without a built tool there is nothing to run.
    if (!std::filesystem::exists(MRTSLTP_CLI_PATH)) GTEST_SKIP() << "no " << MRTSLTP_CLI_PATH;
  }

  Result check(const std::string& arguments) const {
    const std::string out = root() + "/out.txt", err = root() + "/err.txt";
    const std::string command =
        std::string(MRTSLTP_CLI_PATH) + " check " + arguments + " > " + out + " 2> " + err;
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
  }
};

TEST_F(ScenarioCheckCommand, AGoodFilePrintsItsInput) {
  const Result r = check(write("arc.yaml", "name: paper-arc\npath: {paper_case: 4.3-arc}\n"));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "ok: paper-arc (202 positions, 0.402 s of input)\n");
  EXPECT_EQ(r.err, "");
}

TEST_F(ScenarioCheckCommand, ABadFileExitsTwoWithItsOneLine) {
  const std::string file = write("typo.yaml", "pth: {paper_case: 4.3-arc}\n");
  const Result r = check(file);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "mrtsltp: error: " + file + ":1:1: pth: unknown key; did you mean 'path'?\n");
}

TEST_F(ScenarioCheckCommand, AFolderChecksEveryScenarioInNameOrder) {
  write("c.yaml", "path:\n  joints: {positions: [[0, 0, 0, 0, 0, 0], [0.1, 0, 0, 0, 0, 0]]}\n");
  const std::string bad =
      write("b.yaml", "path: {paper_case: 5.2-line}\nevents: [{at_s: 1, resume: true}]\n");
  write("a.yaml", "path: {paper_case: 5.2-line-slow}\n");
  write("notes.txt", "not a scenario\n");
  const Result r = check(root() + "/scenarios");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out.substr(0, 7), "ok: a (");
  EXPECT_NE(r.out.find("\nok: c (2 positions, unlimited feed)\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "mrtsltp: error: " + bad +
                       ":2:28: events[0].resume: resume at 1 s without an earlier stop\n");
}

TEST_F(ScenarioCheckCommand, TheBundledModelIsCheckedWithoutTheSimulation) {
  // `mrtsltp` alone, without the mrtsltp-sim beside it: the bundled robot's scenarios are checked
  // in full; a scenario with another model is handed over to mrtsltp-sim (here: missing, exit 3
  // naming it), before anything is printed.
  const std::string alone = root() + "/alone";
  std::filesystem::create_directories(alone);
  std::filesystem::copy_file(MRTSLTP_CLI_PATH, alone + "/mrtsltp");
  const auto light_check = [&](const std::string& file) {
    const std::string out = root() + "/out.txt", err = root() + "/err.txt";
    const int raw =
        std::system((alone + "/mrtsltp check '" + file + "' > " + out + " 2> " + err).c_str());
    return Result{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
  };
  const std::string arc = write("arc.yaml", "name: paper-arc\npath: {paper_case: 4.3-arc}\n");
  Result r = light_check(arc);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "ok: paper-arc (202 positions, 0.402 s of input)\n");
  const std::string wide =
      write("wide.yaml", "path: {paper_case: 4.3-arc}\nrender: {width: 2000}\n");
  r = light_check(wide);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "mrtsltp: error: " + wide +
                       ":1:1: model: the offscreen buffer 1280x720 is smaller than the frames' "
                       "2000x720 (render.width, render.height); raise <visual><global offwidth "
                       "offheight/> in the model\n");

  std::ofstream(root() + "/models/robot6.xml", std::ios::app) << "<!-- changed -->\n";
  r = light_check(arc);
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("cannot start " + alone + "/mrtsltp-sim for `check`"), std::string::npos)
      << r.err;
  // The whole tool checks that model with MuJoCo (a comment changes nothing).
  EXPECT_EQ(check(arc).status, 0);
}

}  // namespace
}  // namespace mrtsltp::sim
