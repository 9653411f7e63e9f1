// `orchard-bench report` on synthetic result folders (report/report.hpp).
#include "report/report.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"
#include "report/figures.hpp"
#include "runner/scenario.hpp"
#include "tests/runner/support/synthetic_results.hpp"
#include "tests/support/helpers.hpp"

namespace ob::report {
namespace {

namespace fs = std::filesystem;
using test::slurp;

TEST(Report, WritesMarkdownHtmlAndEveryFigure) {
  const std::string dir = test::exampleFolder("report_full");
  ReportOptions o;
  o.command_line = "orchard-bench report " + dir;
  const auto out = writeReport(dir, o);
  EXPECT_EQ(out.markdown_path, dir + "/report.md");
  EXPECT_EQ(out.html_path, dir + "/report.html");
  EXPECT_TRUE(out.warnings.empty()) << out.warnings.front();
  const std::string md = slurp(out.markdown_path);

  // Header: the exact command, revision, machine and every scenario's hash.
  EXPECT_NE(md.find("`synthetic (tests/runner/support/synthetic_results.cpp)`"), std::string::npos);
  EXPECT_NE(md.find("| git revision | `synthetic` |"), std::string::npos);
  EXPECT_NE(md.find("| machine | none: synthetic records |"), std::string::npos);
  EXPECT_NE(md.find("`orchard-bench report " + dir + "`"), std::string::npos);
  for (const char* s : {"grass_crossing", "hidden_rock", "segmenter_sweep", "static_fig8"}) {
    EXPECT_NE(md.find("`" + runner::hashHex(s) + "`"), std::string::npos) << s;
    EXPECT_NE(md.find("## Scenario " + std::string(s)), std::string::npos) << s;
  }
  // Every figure exists, is a readable PNG and is referenced once from the Markdown.
  // 2 overview figures; per scenario top-down + local + global costmaps; 1 sweep.
  ASSERT_EQ(out.figure_paths.size(), 2U + 4U * 3U + 1U);
  for (const auto& f : out.figure_paths) {
    const cv::Mat img = cv::imread(f, cv::IMREAD_COLOR);
    EXPECT_FALSE(img.empty()) << f;
    EXPECT_GE(img.cols, 600) << f;
    const std::string rel = fs::relative(f, dir).string();
    EXPECT_NE(md.find("](" + rel + ")"), std::string::npos) << rel;
  }
  // The paper's Table I row and test-set figures beside our instance-level and pixel-level tables.
  for (const char* v : {"0.827", "0.773", "0.822", "0.832", "0.783", "0.810",
                        "### Instance level (Table I's measure)", "### Pixel level"})
    EXPECT_NE(md.find(v), std::string::npos) << v;
  // A measured row (tests/runner/support: per goal one obstacle, found at 0.8, and a false one
  // at 0.3). Pooled over the seeds: recall 1 at precision 1 from the first point, so the obstacle
  // AP is Ultralytics' perfect 0.995 whatever comes after.
  const std::size_t row = md.find("| grass_crossing / layer_on | oracle");
  ASSERT_NE(row, std::string::npos);
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(line.find("| 0.995 | not measured |"), std::string::npos) << line;
  EXPECT_EQ(line.find("scores constant"), std::string::npos) << line;
  EXPECT_NE(md.find("#### Segmenter sweep"), std::string::npos);
  EXPECT_NE(md.find("`segmenter.confidence=0.45`"), std::string::npos);
  // The sweep table carries the baseline (layer off) and the navigation outcomes the figure draws.
  const std::size_t sweep = md.find("#### Segmenter sweep");
  const std::string sweep_md = md.substr(sweep, md.find("![", sweep) - sweep);
  EXPECT_NE(sweep_md.find("| aborted | path ratio: median | false clears / goal | goals with a collision |"),
            std::string::npos)
      << sweep_md;
  EXPECT_NE(sweep_md.find(" (baseline) | layer off |"), std::string::npos) << sweep_md;
}

//! The data URIs of every <img> of an HTML page, in order.
std::vector<std::string> imageData(const std::string& html) {
  std::vector<std::string> out;
  const std::string marker = "<img alt=\"";
  for (std::size_t at = html.find(marker); at != std::string::npos; at = html.find(marker, at + 1)) {
    const std::size_t src = html.find("src=\"data:image/png;base64,", at);
    const std::size_t begin = src + std::string("src=\"data:image/png;base64,").size();
    out.push_back(html.substr(begin, html.find('"', begin) - begin));
  }
  return out;
}

TEST(Report, HtmlIsSelfContainedAndEmbedsExactlyTheFigureFiles) {
  const std::string dir = test::exampleFolder("report_html");
  const auto out = writeReport(dir, {});
  const std::string html = slurp(out.html_path);
  const auto images = imageData(html);
  ASSERT_EQ(images.size(), out.figure_paths.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    const auto png = base64Decode(images[i]);
    EXPECT_EQ(std::string(png.begin(), png.end()), slurp(out.figure_paths[i])) << out.figure_paths[i];
    EXPECT_FALSE(cv::imdecode(png, cv::IMREAD_COLOR).empty()) << out.figure_paths[i];
  }
  // No script, no network, no external resource of any kind.
  for (const char* banned : {"<script", "http://", "https://", "url(", "<link", "<iframe", "@import"})
    EXPECT_EQ(html.find(banned), std::string::npos) << banned;
  std::size_t src_count = 0;
  for (std::size_t at = html.find("src=\""); at != std::string::npos; at = html.find("src=\"", at + 1)) {
    ++src_count;
    EXPECT_EQ(html.compare(at, 21, "src=\"data:image/png;b"), 0);
  }
  EXPECT_EQ(src_count, images.size());
}

//! Words of a report that read as a non-number ("nan", "inf", "infinity", any case), outside the
//! base64 payloads (they may spell anything).
std::vector<std::string> nonNumbers(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  bool in_base64 = false;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ' ';
    if (in_base64) {
      in_base64 = std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/' || c == '=';
      continue;
    }
    if (std::isalnum(static_cast<unsigned char>(c))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      continue;
    }
    if (word == "nan" || word == "inf" || word == "infinity") out.push_back(word);
    if (word == "base64" && c == ',') in_base64 = true;
    word.clear();
  }
  return out;
}

TEST(Report, SmallAndDegenerateArmsNeverPrintNanInfOrAMeaninglessP) {
  using test::goal;
  std::vector<records::GoalRecord> recs;
  // One seed, two arms: nothing can be tested.
  recs.push_back(goal("one_seed", 0, "layer_off", false, false));
  recs.push_back(goal("one_seed", 0, "layer_on", true, true, 10.5));
  // An arm that only crashed.
  recs.push_back(goal("crashed", 0, "layer_off", false, true));
  recs.push_back(goal("crashed", 0, "layer_on", true, true));
  recs.back().outcome = records::Outcome::kError;
  recs.back().error = "killed by signal 11";
  // A single variant.
  recs.push_back(goal("alone", 0, "layer_on", true, true));
  // Start on the goal (straight line 0), no optimum, no clearance, RTF unknown.
  auto z = goal("degenerate", 0, "layer_off", false, true, 0.0);
  z.straight_line = 0;
  z.optimal_length.reset();
  z.min_clearance.reset();
  z.rtf = 0;
  z.wall_time = 0;
  recs.push_back(z);
  z.variant = "layer_on";
  z.run_id = "degenerate/seed_0/layer_on";
  z.layer = true;
  recs.push_back(z);
  const std::string dir = test::freshDir("report_degenerate");
  test::FolderOptions fo;
  fo.artefacts = false;
  test::writeResultFolder(dir, recs, fo);
  const auto out = writeReport(dir, {});
  for (const auto& path : {out.markdown_path, out.html_path}) {
    const auto bad = nonNumbers(slurp(path));
    EXPECT_TRUE(bad.empty()) << path << ": " << bad.front();
  }
  EXPECT_EQ(nonNumbers("a nan, Inf; base64,nanInf= infinity").size(), 3U) << "the scan itself";
  const std::string md = slurp(out.markdown_path);
  EXPECT_NE(md.find("no paired goals"), std::string::npos);
  EXPECT_NE(md.find("n too small (1 discordant pair)"), std::string::npos);
  EXPECT_NE(md.find("killed by signal 11"), std::string::npos);
  EXPECT_NE(md.find("layer_on (the only variant)"), std::string::npos);
  EXPECT_NE(md.find("no goals"), std::string::npos);
  EXPECT_NE(md.find("| identical in the one pair |"), std::string::npos);
}

TEST(Report, KnownStatisticsAppearInTheTables) {
  using test::goal;
  std::vector<records::GoalRecord> recs;
  // McNemar b = 1, c = 7: p = 18/256 = 0.0703 (not significant at 0.05).
  for (std::uint64_t s = 0; s < 12; ++s) {
    recs.push_back(goal("mcnemar", s, "layer_off", false, s >= 8));
    recs.push_back(goal("mcnemar", s, "layer_on", true, s != 0 && s != 9));
  }
  // Hollander & Wolfe: Wilcoxon exact p = 20/512 = 0.039 (significant, bold).
  const double x[] = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const double y[] = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  for (std::uint64_t s = 0; s < 9; ++s) {
    recs.push_back(goal("wilcoxon", s, "layer_off", false, true, 10.0 * x[s]));
    recs.push_back(goal("wilcoxon", s, "layer_on", true, true, 10.0 * y[s]));
  }
  const std::string dir = test::freshDir("report_known");
  test::FolderOptions fo;
  fo.artefacts = false;
  test::writeResultFolder(dir, recs, fo);
  const std::string md = slurp(writeReport(dir, {}).markdown_path);
  EXPECT_NE(
      md.find("| goal reached | 12 | 4 reached | 10 reached | — | — | 0.070 | McNemar exact; discordant: "
              "1 only layer_off, 7 only layer_on |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| path / straight line | 9 | 1.680 | 1.060 | -0.490 | ["), std::string::npos) << md;
  EXPECT_NE(md.find("| **0.039** | Wilcoxon exact, n = 9 |"), std::string::npos) << md;
  // Wilson 95% of 8/12 aborted: [39.1, 86.2]%.
  EXPECT_NE(md.find("66.7% [39.1, 86.2]%"), std::string::npos) << md;
}

TEST(Report, SameResultsGiveTheSameBytes) {
  const std::string dir = test::exampleFolder("report_determinism");
  ReportOptions a, b;
  a.out_dir = dir + "/a";
  b.out_dir = dir + "/b";
  const auto ra = writeReport(dir, a);
  const auto rb = writeReport(dir, b);
  EXPECT_EQ(slurp(ra.markdown_path), slurp(rb.markdown_path));
  EXPECT_EQ(slurp(ra.html_path), slurp(rb.html_path));
  ASSERT_EQ(ra.figure_paths.size(), rb.figure_paths.size());
  for (std::size_t i = 0; i < ra.figure_paths.size(); ++i)
    EXPECT_EQ(slurp(ra.figure_paths[i]), slurp(rb.figure_paths[i])) << ra.figure_paths[i];
}

TEST(Report, MissingArtefactsLeaveFiguresOutWithANote) {
  const std::string dir = test::freshDir("report_no_artefacts");
  std::vector<records::GoalRecord> recs;
  for (std::uint64_t s = 0; s < 3; ++s) {
    recs.push_back(test::goal("bare", s, "layer_off", false, true, 13.0));
    recs.push_back(test::goal("bare", s, "layer_on", true, true, 10.5));
  }
  test::FolderOptions fo;
  fo.artefacts = false;
  test::writeResultFolder(dir, recs, fo);
  fs::create_directories(dir + "/report_figures");
  { std::ofstream(dir + "/report_figures/stale_scenario_topdown.png") << "old"; }
  const auto out = writeReport(dir, {});
  ASSERT_EQ(out.warnings.size(), 1U);
  EXPECT_EQ(out.warnings[0], "bare maps: no seed has the run folders of every variant with topdown.png");
  const std::string md = slurp(out.markdown_path);
  EXPECT_NE(
      md.find("Figure left out (bare maps): no seed has the run folders of every variant with topdown.png."),
      std::string::npos);
  EXPECT_EQ(out.figure_paths.size(), 2U);  // the overview charts need no artefact
  EXPECT_FALSE(fs::exists(dir + "/report_figures/stale_scenario_topdown.png")) << "a stale figure survived";
}

TEST(Report, RefusesAFolderThatHoldsNoResults) {
  const std::string dir = test::freshDir("report_empty");
  try {
    writeReport(dir, {});
    FAIL();
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir + "/suite.json: missing (expected a result folder written by `suite` or `merge`)");
  }
  EXPECT_FALSE(fs::exists(dir + "/report.md"));
}

TEST(Report, CommandLine) {
  const std::string dir = test::exampleFolder("report_cli");
  auto r = test::runCommand(std::string(OB_CLI) + " report " + dir + " --out " + dir + "/rep");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "report: " + dir + "/rep/report.md, " + dir + "/rep/report.html (15 figures)\n");
  EXPECT_NE(slurp(dir + "/rep/report.md").find("`orchard-bench report " + dir + " --out " + dir + "/rep`"),
            std::string::npos);
  r = test::runCommand(std::string(OB_CLI) + " report " + dir + " --baseline nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "orchard-bench: error: --baseline: no scenario of " + dir + " has a variant \"nope\"\n");
  r = test::runCommand(std::string(OB_CLI) + " report " + dir + " --alpha 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = test::runCommand(std::string(OB_CLI) + " report " + dir + "/absent");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "orchard-bench: error: " + dir + "/absent: no such result folder\n");
}

// Issue 16: where a test had too few informative pairs, the report says how many it needs and
// what --seeds would give them (an estimate); for a significant one, the effect and its interval
// come before the p.
TEST(Report, SaysWhatMoreSeedsWouldGiveAndPutsTheEffectFirst) {
  using test::goal;
  std::vector<records::GoalRecord> recs;
  // 3 seeds, each a pair only layer_on reached: 3 discordant pairs, 3 : 0.
  for (std::uint64_t s = 0; s < 3; ++s) {
    recs.push_back(goal("few", s, "layer_off", false, false));
    recs.push_back(goal("few", s, "layer_on", true, true));
  }
  // 5 seeds, 4 : 1 discordant: at that split McNemar needs 12 (stats_test), 1 per seed.
  for (std::uint64_t s = 0; s < 5; ++s) {
    recs.push_back(goal("split", s, "layer_off", false, s == 0));
    recs.push_back(goal("split", s, "layer_on", true, s != 0));
  }
  // Hollander & Wolfe (KnownStatisticsAppearInTheTables): Wilcoxon exact p = 0.039.
  const double x[] = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const double y[] = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  for (std::uint64_t s = 0; s < 9; ++s) {
    recs.push_back(goal("wilcoxon", s, "layer_off", false, true, 10.0 * x[s]));
    recs.push_back(goal("wilcoxon", s, "layer_on", true, true, 10.0 * y[s]));
  }
  const std::string dir = test::freshDir("report_seeds_needed");
  test::FolderOptions fo;
  fo.artefacts = false;
  test::writeResultFolder(dir, recs, fo);
  const std::string md = slurp(writeReport(dir, {}).markdown_path);
  EXPECT_NE(md.find("### What the tests say"), std::string::npos) << md;
  EXPECT_NE(md.find("| few | layer_on vs layer_off | goals reached (discordant pairs) | 3 in 3 | 3 : 0 | 6 | "
                    "`--seeds 6` | 6 | `--seeds 6` |"),
            std::string::npos)
      << md;
  // 4 : 1 in 5 seeds: 6 if all went one way, 12 at the observed split (stats_test), 1 per seed.
  EXPECT_NE(
      md.find("| split | layer_on vs layer_off | goals reached (discordant pairs) | 5 in 5 | 4 : 1 | 6 | "
              "`--seeds 6` | 12 | `--seeds 12` |"),
      std::string::npos)
      << md;
  // The effect and its interval, then p.
  const auto at = md.find("- `wilcoxon`, layer_on vs layer_off, path / straight line: Δ median -0.490 [");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string line = md.substr(at, md.find('\n', at) - at);
  EXPECT_LT(line.find("(bootstrap 95% CI)"), line.find("p = 0.039")) << line;
  EXPECT_NE(line.find("(Wilcoxon exact, n = 9)"), std::string::npos) << line;
}

// A table of contents with anchors in both renderings; every link has its target.
TEST(Report, HasATableOfContentsWithAnchors) {
  const std::string dir = test::exampleFolder("report_toc", 3);
  const auto out = writeReport(dir, {});
  const std::string md = slurp(out.markdown_path), html = slurp(out.html_path);
  EXPECT_NE(md.find("- [Overview](#overview)"), std::string::npos) << md.substr(0, 3000);
  EXPECT_NE(md.find("<a id=\"scenario-grass_crossing\"></a>\n\n## Scenario grass_crossing"),
            std::string::npos);
  EXPECT_NE(md.find("  - [Per variant](#per-variant)"), std::string::npos);
  EXPECT_NE(md.find("  - [Per variant](#per-variant-1)"), std::string::npos);  // the second scenario's
  EXPECT_NE(html.find("<nav class=\"toc\">"), std::string::npos);
  int links = 0;
  for (std::size_t p = html.find("<a href=\"#"); p != std::string::npos;
       p = html.find("<a href=\"#", p + 1)) {
    const std::size_t b = p + 10;
    const std::string id = html.substr(b, html.find('"', b) - b);
    EXPECT_NE(html.find(" id=\"" + id + "\""), std::string::npos) << "no target for #" << id;
    ++links;
  }
  EXPECT_GE(links, 10);
}

TEST(Report, AnchorsAreGithubStyle) {
  EXPECT_EQ(anchor("Scenario `rock_in_grass`"), "scenario-rock_in_grass");
  EXPECT_EQ(anchor("Segmentation against the paper's Table I"), "segmentation-against-the-papers-table-i");
  EXPECT_EQ(anchor("Paired on (seed, goal) against the baseline"),
            "paired-on-seed-goal-against-the-baseline");
}

// The costmap panels show every variant at one moment: the synthetic layer_on arm touches the
// grass at 7 s, so the panels are the 5 s moments of both arms (records::MomentIndex).
TEST(Report, CostmapPanelsShowOneCommonMoment) {
  const std::string dir = test::exampleFolder("report_moment", 3);
  const std::string md = slurp(writeReport(dir, {}).markdown_path);
  const auto at = md.find(
      "grass_crossing, seed 0: the local costmap of each variant at sim time t = 5 s, the "
      "last common moment before the first variant (layer_on) touched the grass at t = 7.0 s");
  EXPECT_NE(at, std::string::npos) << md;
  // Static runs all stand for the scenario's duration: their final costmaps are the common moment.
  EXPECT_NE(
      md.find("static_fig8, seed 0: the local costmap of each variant after the robot stood at its start "
              "pose for the scenario's duration"),
      std::string::npos);
  // Where the ratio is defined, why it can be below 1.
  EXPECT_NE(md.find("within the goal checker's xy_goal_tolerance"), std::string::npos);
}

TEST(Report, MapsOfTheSeedAskedFor) {
  const std::string dir = test::exampleFolder("report_maps_seed", 3);
  ReportOptions o;
  o.maps_seed = 2;
  const std::string md = slurp(writeReport(dir, o).markdown_path);
  EXPECT_NE(md.find("grass_crossing, seed 2: the world from above"), std::string::npos) << md;
  EXPECT_EQ(md.find("grass_crossing, seed 0: the world from above"), std::string::npos);
  o.maps_seed = 99;
  EXPECT_THROW(writeReport(dir, o), UserError);
  const auto r = test::runCommand(std::string(OB_CLI) + " report " + dir + " --maps-seed 99");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--maps-seed: expected a seed with records in " + dir + ", got 99"), std::string::npos)
      << r.err;
}

// The colour bar's colours are those of the costmap PNGs (RViz's palette over Nav2's scale).
TEST(Report, ColourBarUsesTheCostmapPalette) {
  for (int c = 1; c <= 255; ++c) {
    const Rgb got = costmapColour(static_cast<unsigned char>(c));
    const auto want = test::rvizCostmapColour(static_cast<unsigned char>(c));
    EXPECT_EQ((std::array<int, 3>{got.r, got.g, got.b}), (std::array<int, 3>{want[0], want[1], want[2]}))
        << "cost " << c;
  }
}

// --svg: every figure also as SVG beside its PNG, the same drawing (same size, its text as text),
// well-formed XML; without it, no SVG is written and stale ones are removed.
TEST(Report, SvgFiguresBesideThePngs) {
  const std::string dir = test::exampleFolder("report_svg", 3);
  ReportOptions o;
  o.svg = true;
  const auto out = writeReport(dir, o);
  ASSERT_EQ(out.svg_paths.size(), out.figure_paths.size());
  for (std::size_t i = 0; i < out.svg_paths.size(); ++i) {
    EXPECT_EQ(fs::path(out.svg_paths[i]).replace_extension(".png").string(), out.figure_paths[i]);
    const std::string svg = slurp(out.svg_paths[i]);
    const cv::Mat png = cv::imread(out.figure_paths[i], cv::IMREAD_COLOR);
    const std::string size =
        "width=\"" + std::to_string(png.cols) + "\" height=\"" + std::to_string(png.rows) + "\"";
    EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" " + size), std::string::npos)
        << out.svg_paths[i];
    EXPECT_NE(svg.find("<text "), std::string::npos) << out.svg_paths[i];
    const auto r = test::runCommand(
        "python3 -c \"import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])\" " + out.svg_paths[i]);
    EXPECT_EQ(r.exit_code, 0) << out.svg_paths[i] << ": " << r.err;
  }
  EXPECT_NE(slurp(dir + "/report_figures/path_ratio.svg").find(">path / straight line</text>"),
            std::string::npos);
  writeReport(dir, {});
  EXPECT_FALSE(fs::exists(dir + "/report_figures/path_ratio.svg")) << "a stale SVG is removed";
}

}  // namespace
}  // namespace ob::report
