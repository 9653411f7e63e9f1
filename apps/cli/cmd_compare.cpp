// orchard-bench compare: two result folders (before / after a change) as paired deltas.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "apps/cli/commands.hpp"
#include "report/compare.hpp"
#include "report/report.hpp"

namespace ob::cli {

void addCompareCommand(CommandRegistry& registry) {
  struct Options {
    std::string a, b, out;
    report::CompareOptions compare;
    bool fail_on_change = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = registry.add(
      "compare", "Compare result folder B against A, paired on (scenario, seed, variant, goal)",
      [o, &registry] {
        report::CompareOptions opts = o->compare;
        opts.command_line = commandLine(registry.app());
        const auto a = report::loadResultSet(o->a);
        const auto b = report::loadResultSet(o->b);
        const auto res = report::compareResults(a, b, opts);
        std::fputs(res.doc.markdown().c_str(), stdout);
        if (!o->out.empty()) {
          const auto written = report::writeDocument(res.doc, o->out, "compare", "orchard-bench compare");
          std::fprintf(stderr, "compare: %s, %s\n", written.markdown_path.c_str(), written.html_path.c_str());
        }
        std::fprintf(stderr, "compare: %zu significant changes in %d paired tests (alpha %g)\n",
                     res.changes.size(), res.tests, opts.alpha);
        return o->fail_on_change && !res.changes.empty() ? 1 : 0;
      });
  app->add_option("a", o->a, "Result folder A (before)")->required();
  app->add_option("b", o->b, "Result folder B (after)")->required();
  app->add_option("--out", o->out, "Also write compare.md and compare.html into this folder");
  app->add_option("--alpha", o->compare.alpha, "Significance level that flags a change")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 0.5));
  app->add_option("--resamples", o->compare.resamples, "Bootstrap resamples of each interval")
      ->capture_default_str()
      ->check(CLI::Range(100, 1000000));
  app->add_flag("--fail-on-change", o->fail_on_change, "Exit with 1 when any change is flagged");
}

}  // namespace ob::cli
