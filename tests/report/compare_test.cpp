// `orchard-bench compare A B`: paired deltas between two result folders.
#include "report/compare.hpp"

#include <gtest/gtest.h>

#include "report/analysis.hpp"
#include "tests/runner/support/synthetic_results.hpp"
#include "tests/support/helpers.hpp"

namespace ob::report {
namespace {

using test::goal;

//! 10 seeds of `crossing` (layer_off / layer_on) and 10 of `rows` (layer_on only). In B, the
//! layer_on paths of `crossing` are 10% shorter, and two of its goals that A aborted are reached.
std::pair<std::string, std::string> beforeAfter(const std::string& name, bool drop_rows_in_b = false) {
  std::vector<records::GoalRecord> a, b;
  for (std::uint64_t s = 0; s < 10; ++s) {
    const double driven = 11.0 + 0.17 * static_cast<double>(s);  // distinct, so the differences are too
    a.push_back(goal("crossing", s, "layer_off", false, true, 13.0));
    b.push_back(a.back());
    a.push_back(goal("crossing", s, "layer_on", true, s >= 2, driven));
    b.push_back(goal("crossing", s, "layer_on", true, true, 0.9 * driven));
    a.push_back(goal("rows", s, "layer_on", true, true, 10.5));
    if (!drop_rows_in_b) b.push_back(a.back());
  }
  const std::string da = test::freshDir(name + "_a"), db = test::freshDir(name + "_b");
  test::FolderOptions o;
  o.artefacts = false;
  test::writeResultFolder(da, a, o);
  test::writeResultFolder(db, b, o);
  return {da, db};
}

TEST(Compare, FlagsSignificantChangesWithTheirTest) {
  const auto [da, db] = beforeAfter("compare");
  const auto res = compareResults(loadResultSet(da), loadResultSet(db), {});
  // crossing/layer_on path ratio: all 8 pairs both reached got shorter, distinct differences:
  // exact Wilcoxon p = 2 / 2^8. Goal reached: 2 discordant pairs, n too small.
  ASSERT_EQ(res.changes.size(), 3U);
  std::vector<std::string> metrics;
  for (const auto& c : res.changes) {
    EXPECT_EQ(c.scenario, "crossing");
    EXPECT_EQ(c.variant, "layer_on");
    metrics.push_back(c.metric);
  }
  EXPECT_EQ(metrics, (std::vector<std::string>{"path_ratio", "optimal_ratio", "time_to_goal"}));
  EXPECT_EQ(res.changes[0].text.find("crossing / layer_on: path / straight line median "), 0U)
      << res.changes[0].text;
  EXPECT_NE(res.changes[0].text.find("Wilcoxon signed-rank p = 0.008"), std::string::npos)
      << res.changes[0].text;
  const std::string md = res.doc.markdown();
  EXPECT_NE(
      md.find("| layer_on | goals reached | 10 | 8/10 (80.0%) | 10/10 (100.0%) | +20.0 pp | — | n too small "
              "(2 discordant pairs) |  |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| **0.008** | **changed** |"), std::string::npos) << md;
  // Unchanged arms: identical in every pair, no flag.
  EXPECT_NE(md.find("identical in all 10 pairs"), std::string::npos);
  EXPECT_TRUE(res.notes.empty());
}

TEST(Compare, NamesWhatIsOnlyInOneFolder) {
  const auto [da, db] = beforeAfter("compare_missing", true);
  const auto res = compareResults(loadResultSet(da), loadResultSet(db), {});
  ASSERT_EQ(res.notes.size(), 1U);
  EXPECT_EQ(res.notes[0], "scenario rows is only in A: not compared");
}

TEST(Compare, CommandLine) {
  const auto [da, db] = beforeAfter("compare_cli");
  const std::string cli = OB_CLI;
  auto r = test::runCommand(cli + " compare " + da + " " + db + " --out " + db + "/cmp");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("# orchard-bench compare: B against A", 0), 0U) << r.out;
  EXPECT_EQ(test::slurp(db + "/cmp/compare.md"), r.out);
  EXPECT_NE(r.err.find("compare: 3 significant changes in"), std::string::npos) << r.err;
  r = test::runCommand(cli + " compare " + da + " " + db + " --fail-on-change");
  EXPECT_EQ(r.exit_code, 1);
  r = test::runCommand(cli + " compare " + da + " " + da + " --fail-on-change");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("No significant change at α = 0.050"), std::string::npos);
  r = test::runCommand(cli + " compare " + da + " " + db + "/nothing");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "orchard-bench: error: " + db + "/nothing: no such result folder\n");
}

}  // namespace
}  // namespace ob::report
