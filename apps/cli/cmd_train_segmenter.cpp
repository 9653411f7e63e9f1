// orchard-bench train-segmenter: trains the `forest` segmenter on a YOLO-seg dataset (as
// `orchard-bench dataset` writes it) and reports precision, recall and IoU on the held-out split.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/cli/commands.hpp"
#include "apps/cli/progress.hpp"
#include "apps/cli/segmentation_report.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/forest_segmenter.hpp"
#include "pipeline/perception/instance_metrics.hpp"
#include "pipeline/perception/segmentation_dataset.hpp"
#include "pipeline/perception/segmentation_metrics.hpp"

namespace ob::cli {
namespace {
namespace fs = std::filesystem;
using namespace ob::perception;

struct TrainOptions {
  std::string data;
  std::string out;
  std::string train_split = "train";
  std::string val_split;  // empty: val, else test
  std::string metrics_json;
  bool no_depth = false;
  ForestTrainingParams forest;
  bool quiet = false;
};

std::vector<LabelledFrame> loadSplit(const DatasetInfo& info, const std::string& split, bool quiet) {
  std::vector<LabelledFrame> frames;
  const std::vector<std::string> stems = datasetStems(info, split);
  Progress progress("train-segmenter: loading " + split, "images", static_cast<long>(stems.size()),
                    quiet || stems.empty());
  for (const auto& stem : stems) {
    frames.push_back(loadDatasetFrame(info, split, stem));
    progress.advance();
  }
  return frames;
}

int runTrain(const TrainOptions& o) {
  const DatasetInfo info = readDatasetInfo(o.data);
  const std::vector<LabelledFrame> train = loadSplit(info, o.train_split, o.quiet);
  if (train.empty())
    throw UserError(o.data + ": expected training images in images/" + o.train_split + "/, found none");
  std::string val_split = o.val_split;
  if (val_split.empty()) val_split = datasetStems(info, "val").empty() ? "test" : "val";
  const std::vector<LabelledFrame> held_out = loadSplit(info, val_split, o.quiet);
  if (held_out.empty())
    throw UserError(o.data + ": expected held-out images in images/" + val_split +
                    "/ (a val or test split), found none");

  ForestTrainingParams params = o.forest;
  const bool all_depth =
      std::all_of(train.begin(), train.end(), [](const LabelledFrame& f) { return !f.depth.empty(); }) &&
      std::all_of(held_out.begin(), held_out.end(), [](const LabelledFrame& f) { return !f.depth.empty(); });
  params.use_depth = !o.no_depth && all_depth;
  std::cout << "train-segmenter: " << train.size() << " training and " << held_out.size() << " held-out ("
            << val_split << ") images, " << (params.use_depth ? "with" : "without") << " depth features\n";

  std::cout.flush();  // the line above first: progress goes to stderr
  if (!o.quiet) std::fprintf(stderr, "train-segmenter: training %d trees...\n", params.trees);
  ForestModel model = ForestModel::train(train, params);
  model.save(o.out);

  // Held-out evaluation with the saved model, as `segment --backend forest` would run it.
  ForestSegmenter segmenter(ForestModel::load(o.out));
  ConfusionMatrix cm;
  DetectionCounts instances;
  const std::vector<std::string> stems = datasetStems(info, val_split);
  Progress progress("train-segmenter: evaluating", "images", static_cast<long>(held_out.size()), o.quiet);
  for (std::size_t k = 0; k < held_out.size(); ++k, progress.advance()) {
    const LabelledFrame& frame = held_out[k];
    SegmenterInput input;
    input.rgb = &frame.rgb;
    input.depth = params.use_depth ? &frame.depth : nullptr;
    const Segmentation seg = segmenter.segment(input);
    cm.addFrameClasses(seg.classes, frame.classes);
    addInstanceFrame(instances, seg.instances,
                     loadDatasetInstances(info, val_split, stems[k], frame.rgb.width, frame.rgb.height),
                     kInstanceMatchIou, kAnnotationMinAreaPx);
  }
  progress.finish();
  std::cout << "held-out (" << val_split << "):\n"
            << instanceMetricsTable(instances) << metricsTable(cm) << "model: " << o.out << "\n";
  if (!o.metrics_json.empty()) {
    nlohmann::json report = {{"data", o.data},
                             {"model", o.out},
                             {"train_images", train.size()},
                             {"held_out_split", val_split},
                             {"held_out_images", held_out.size()},
                             {"use_depth", params.use_depth},
                             {"cell_px", params.cell_px},
                             {"trees", params.trees},
                             {"max_depth", params.max_depth},
                             {"seed", params.seed},
                             {"held_out", metricsJson(cm)},
                             {"held_out_instance_level", instanceMetricsJson(instances)}};
    writeFileAtomic(o.metrics_json, dumpJson(report, 1) + "\n");
  }
  return 0;
}

}  // namespace

void addTrainSegmenterCommand(CommandRegistry& registry) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* app =
      registry.add("train-segmenter",
                   "Train the forest segmenter on a YOLO-seg dataset; prints held-out precision, recall, IoU",
                   [o] { return runTrain(*o); });
  app->add_option("--data", o->data, "dataset root (data.yaml, images/, labels/ or masks/, depth/)")
      ->required();
  app->add_option("--out", o->out, "model file to write (YAML)")->required();
  app->add_option("--train-split", o->train_split, "split to train on")->capture_default_str();
  app->add_option("--val-split", o->val_split, "held-out split (default: val, else test)");
  app->add_option("--metrics-json", o->metrics_json, "also write the held-out metrics here");
  app->add_flag("--no-depth", o->no_depth, "do not use the depth features even when the dataset has depth");
  app->add_option("--cell-px", o->forest.cell_px, "cell edge [px]; one decision per cell")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app->add_option("--trees", o->forest.trees, "number of trees")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app->add_option("--max-depth", o->forest.max_depth, "deepest split")
      ->capture_default_str()
      ->check(CLI::Range(1, 30));
  app->add_option("--max-samples-per-class", o->forest.max_samples_per_class, "training cells kept per class")
      ->capture_default_str()
      ->check(CLI::Range(10, 10000000));
  app->add_option("--seed", o->forest.seed, "seed of the training-cell selection")->capture_default_str();
  app->add_flag("--quiet,-q", o->quiet, "No progress output");
}

}  // namespace ob::cli
