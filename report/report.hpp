#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "report/analysis.hpp"
#include "report/document.hpp"
#include "report/result_set.hpp"

namespace ob::report {

struct ReportOptions {
  std::string out_dir;    //!< where report.md, report.html, report_figures/ go; "" = the results folder
  std::string baseline;   //!< baseline variant (AnalysisOptions::baseline); "" = layer off, else first
  double alpha = 0.05;    //!< significance level of the flags (two-sided tests, no multiplicity correction)
  int resamples = 10000;  //!< bootstrap resamples
  std::string command_line;  //!< the report command, recorded in the header
  //! Seed of the maps, costmaps and localisation figures; unset: the first seed with every
  //! variant's artefacts. writeReport throws UserError when no scenario has it.
  std::optional<std::uint64_t> maps_seed;
  //! Also write every figure as SVG (report_figures/*.svg beside the PNGs).
  bool svg = false;
};

//! What writeReport wrote, and what it could not draw (a missing artefact, an unreadable PNG).
struct ReportOutput {
  std::string markdown_path;
  std::string html_path;
  std::vector<std::string> figure_paths;
  std::vector<std::string> svg_paths;  //!< with ReportOptions::svg: the figures as SVG
  std::vector<std::string> warnings;
};

//! The report of a result folder as a Document (tables, notes, figures with their PNG bytes).
//! Figures that cannot be drawn are left out with a note in the text and a line in `warnings`.
Document buildReport(const ResultSet& results, const SuiteAnalysis& analysis, const ReportOptions& options,
                     std::vector<std::string>* warnings = nullptr);

//! Reads `results_dir`, analyses it and writes OUT/report.md, OUT/report.html (self-contained) and
//! OUT/report_figures/*.png, each atomically. Throws UserError when the folder is not a result
//! folder.
ReportOutput writeReport(const std::string& results_dir, const ReportOptions& options);

//! Writes `doc` as OUT/<stem>.md and OUT/<stem>.html plus its figures (paths relative to OUT),
//! with `svg` also each figure's SVG beside its PNG; removes PNGs and SVGs in the figures' folders
//! that `doc` no longer references.
ReportOutput writeDocument(const Document& doc, const std::string& out_dir, const std::string& stem,
                           const std::string& title, bool svg = false);

}  // namespace ob::report
