// orchard-bench report: report.md + a self-contained report.html from a suite's result folder.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "apps/cli/commands.hpp"
#include "report/report.hpp"

namespace ob::cli {

void addReportCommand(CommandRegistry& registry) {
  struct Options {
    std::string dir;
    report::ReportOptions report;
    std::uint64_t maps_seed = 0;
    const CLI::Option* maps_seed_flag = nullptr;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = registry.add(
      "report", "Write report.md and a self-contained report.html (figures embedded) for a result folder",
      [o, &registry] {
        report::ReportOptions opts = o->report;
        if (o->maps_seed_flag->count() > 0) opts.maps_seed = o->maps_seed;
        opts.command_line = commandLine(registry.app());
        const auto out = report::writeReport(o->dir, opts);
        for (const auto& w : out.warnings) std::fprintf(stderr, "report: warning: %s\n", w.c_str());
        std::printf("report: %s, %s (%zu figures%s)\n", out.markdown_path.c_str(), out.html_path.c_str(),
                    out.figure_paths.size(),
                    opts.svg ? (", also as SVG: " + std::to_string(out.svg_paths.size())).c_str() : "");
        return 0;
      });
  app->add_option("dir", o->dir, "Result folder (written by suite or merge)")->required();
  app->add_option("--out", o->report.out_dir, "Write the report here instead of into the result folder");
  app->add_option("--baseline", o->report.baseline,
                  "Variant to compare the others with (default: the one with the layer off, else the first)");
  app->add_option("--alpha", o->report.alpha, "Significance level of the flagged p-values")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 0.5));
  app->add_option("--resamples", o->report.resamples, "Bootstrap resamples of each interval")
      ->capture_default_str()
      ->check(CLI::Range(100, 1000000));
  o->maps_seed_flag = app->add_option("--maps-seed", o->maps_seed,
                                      "Seed of the map, costmap and localisation figures (default: the "
                                      "first seed with every variant's run folder)")
                          ->check(unsignedInteger());
  app->add_flag("--svg", o->report.svg, "Also write every figure as SVG (report_figures/*.svg)");
}

}  // namespace ob::cli
