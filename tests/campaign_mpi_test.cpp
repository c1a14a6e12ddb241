// `mpirun -np 2 radreg campaign`: the JSON of the one-process campaign, byte for byte; a bad
// scenario or a rank that dies ends the job with a clear non-zero exit, never a hang.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "test_util.hpp"
#include "tool_runner.hpp"

namespace {

using radreg::test::runArgv;
using radreg::test::ToolResult;

std::vector<std::string> mpirun(int processes) {
  std::vector<std::string> argv = {RADREG_MPIEXEC, "-np", std::to_string(processes),
                                   "--oversubscribe"};
  if (::geteuid() == 0) argv.push_back("--allow-run-as-root");  // CI containers run as root
  return argv;
}

std::vector<std::string> campaign(const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {RADREG_TOOL, "campaign"};
  for (const char* f : {"paper-4.2-L1km.yaml", "paper-4.3-L5km.yaml", "association-small.yaml",
                        "network-4-short.yaml"})
    argv.push_back(radreg::test::scenarioPath(f));
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string stdoutOf(const std::vector<std::string>& argv, int* status) {
  const std::string path = ::testing::TempDir() + "radreg_mpi_" + std::to_string(::getpid()) + "_" +
                           std::to_string(rand()) + ".json";
  FILE* f = std::fopen(path.c_str(), "w");
  if (f) std::fclose(f);
  const ToolResult r = runArgv(argv, 300.0, path);
  *status = r.timed_out ? -2 : r.status;
  std::string out;
  if (FILE* in = std::fopen(path.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, in)) > 0) out.append(buf, n);
    std::fclose(in);
  }
  std::remove(path.c_str());
  if (*status != 0) ADD_FAILURE() << r.out;
  return out;
}

// 4 scenarios x 24 runs over 2 ranks in chunks as they ask (different sizes, in no fixed
// order): the JSON is the one-process campaign's.
TEST(CampaignMpi, TwoRanksGiveTheJsonOfOneProcess) {
  int one_status = 0, two_status = 0;
  const std::vector<std::string> options = {"--runs", "24", "--threads", "1", "--json", "--quiet"};
  const std::string one = stdoutOf(campaign(options), &one_status);
  const std::string two = stdoutOf(mpirun(2) + campaign(options), &two_status);
  ASSERT_EQ(one_status, 0);
  ASSERT_EQ(two_status, 0);
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, two);
  // Two threads per rank: the same again.
  const std::vector<std::string> threaded = {"--runs", "24", "--threads", "2", "--json", "--quiet"};
  EXPECT_EQ(stdoutOf(mpirun(2) + campaign(threaded), &two_status), one);
}

TEST(CampaignMpi, ABadScenarioEndsTheJobBeforeAnyRun) {
  const std::string bad = ::testing::TempDir() + "radreg_mpi_bad.yaml";
  if (FILE* f = std::fopen(bad.c_str(), "w")) {
    std::fputs("name: x\nradars: [1, 2\n", f);
    std::fclose(f);
  }
  // Many runs: were the runs started before the check, this would take minutes.
  const ToolResult r = runArgv(mpirun(2) + campaign({bad, "--runs", "5000", "--quiet"}), 120.0);
  EXPECT_FALSE(r.timed_out) << r.out;
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("radreg: error: " + bad), std::string::npos) << r.out;
  EXPECT_LT(r.seconds, 60.0) << r.out;
  std::remove(bad.c_str());
}

TEST(CampaignMpi, ARankThatDiesEndsTheJobWithAnError) {
  for (const char* rank : {"0", "1"}) {
    const ToolResult r = runArgv(
        mpirun(2) +
            std::vector<std::string>{"-x", std::string("RADREG_CAMPAIGN_KILL_RANK=") + rank} +
            campaign({"--runs", "200", "--quiet"}),
        120.0);
    EXPECT_FALSE(r.timed_out) << rank << r.out;
    EXPECT_NE(r.status, 0) << rank << r.out;
    EXPECT_NE(r.out.find("signal 9"), std::string::npos) << rank << r.out;
  }
}

}  // namespace
