#include "pipeline/perception/forest_model.hpp"

#include <algorithm>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>
#include <random>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/random.hpp"
#include "msgs/labels.hpp"
#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {

namespace {

constexpr int kFormatVersion = 1;
constexpr const char* kMetaNode = "orchard_bench_forest";
constexpr const char* kForestNode = "forest";

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

struct ForestModel::OpenCvForest {
  cv::Ptr<cv::ml::RTrees> rtrees;
};

ForestModel::ForestModel() = default;
ForestModel::~ForestModel() = default;
ForestModel::ForestModel(ForestModel&&) noexcept = default;
ForestModel& ForestModel::operator=(ForestModel&&) noexcept = default;

void ForestTrainingParams::validate() const {
  auto bad = [](const std::string& field, const std::string& expected, const std::string& got) {
    throw UserError("forest training: " + field + ": expected " + expected + ", got " + got);
  };
  if (cell_px < 1 || cell_px > 64) bad("cell_px", "1..64 [px]", std::to_string(cell_px));
  if (trees < 1 || trees > 1000) bad("trees", "1..1000", std::to_string(trees));
  if (max_depth < 1 || max_depth > 30) bad("max_depth", "1..30", std::to_string(max_depth));
  if (min_sample_count < 1) bad("min_sample_count", ">= 1", std::to_string(min_sample_count));
  if (max_samples_per_class < 10)
    bad("max_samples_per_class", ">= 10", std::to_string(max_samples_per_class));
  if (!(min_cell_purity >= 0.0 && min_cell_purity <= 1.0))
    bad("min_cell_purity", "0..1", std::to_string(min_cell_purity));
}

ForestModel ForestModel::train(const std::vector<LabelledFrame>& frames, const ForestTrainingParams& params) {
  params.validate();
  if (frames.empty()) throw UserError("forest training: expected at least one labelled frame, got none");
  const int dims = forestFeatureCount(params.use_depth);
  std::vector<float> features;               // all candidate cells, dims floats each
  std::array<std::vector<int>, 3> by_class;  // candidate cell indices per SegClass
  for (const auto& frame : frames) {
    if (frame.classes.width != frame.rgb.width || frame.classes.height != frame.rgb.height)
      throw UserError("forest training: " + frame.name + ": label image size differs from the image's");
    if (params.use_depth && frame.depth.empty())
      throw UserError("forest training: " + frame.name +
                      ": expected a depth image (depth/<split>/<name>.png); train without depth features "
                      "(--no-depth) for a dataset without depth");
    const ForestFeatureGrid grid = computeForestFeatures(frame.rgb, params.use_depth ? &frame.depth : nullptr,
                                                         params.cell_px, params.use_depth);
    // Share of each class in each cell.
    const cv::Mat classes = toCvMat(frame.classes);
    std::array<cv::Mat, 3> share;
    for (int c = 0; c < 3; ++c) {
      cv::Mat one;
      cv::Mat(classes == c).convertTo(one, CV_32F, 1.0 / 255.0);
      cv::copyMakeBorder(one, one, 0, grid.rows * params.cell_px - one.rows, 0,
                         grid.cols * params.cell_px - one.cols, cv::BORDER_REPLICATE);
      cv::resize(one, share[c], cv::Size(grid.cols, grid.rows), 0, 0, cv::INTER_AREA);
    }
    for (int r = 0; r < grid.rows; ++r) {
      for (int col = 0; col < grid.cols; ++col) {
        int best = 0;
        for (int c = 1; c < 3; ++c)
          if (share[c].at<float>(r, col) > share[best].at<float>(r, col)) best = c;
        if (share[best].at<float>(r, col) < params.min_cell_purity) continue;
        by_class[best].push_back(static_cast<int>(features.size() / dims));
        const float* f = grid.cell(r, col);
        features.insert(features.end(), f, f + dims);
      }
    }
  }
  // A balanced random subset: every class contributes at most max_samples_per_class cells.
  Rng rng = makeRng(params.seed, "perception.forest.samples");
  std::vector<int> chosen;
  std::vector<int> responses;
  for (int c = 0; c < 3; ++c) {
    auto& idx = by_class[c];
    if (idx.empty())
      throw UserError("forest training: no training cell of class '" +
                      std::string(c == 0   ? "obstacle"
                                  : c == 1 ? "traversable"
                                           : "background") +
                      "' in the dataset (expected labelled frames with obstacles, traversable vegetation and "
                      "background)");
    std::shuffle(idx.begin(), idx.end(), rng);
    if (static_cast<int>(idx.size()) > params.max_samples_per_class) idx.resize(params.max_samples_per_class);
    chosen.insert(chosen.end(), idx.begin(), idx.end());
    responses.insert(responses.end(), idx.size(), c);
  }
  cv::Mat samples(static_cast<int>(chosen.size()), dims, CV_32F);
  for (std::size_t i = 0; i < chosen.size(); ++i)
    std::copy_n(features.data() + static_cast<std::size_t>(chosen[i]) * dims, dims,
                samples.ptr<float>(static_cast<int>(i)));
  const cv::Mat labels(static_cast<int>(responses.size()), 1, CV_32S, responses.data());

  auto rtrees = cv::ml::RTrees::create();
  rtrees->setMaxDepth(params.max_depth);
  rtrees->setMinSampleCount(params.min_sample_count);
  rtrees->setRegressionAccuracy(0);
  rtrees->setUseSurrogates(false);
  rtrees->setMaxCategories(3);
  rtrees->setCalculateVarImportance(false);
  rtrees->setActiveVarCount(0);  // sqrt(features) per split
  rtrees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, params.trees, 0));
  rtrees->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, labels.clone()));

  ForestModel model;
  model.cv_ = std::make_unique<OpenCvForest>();
  model.cv_->rtrees = rtrees;
  model.cell_px_ = params.cell_px;
  model.use_depth_ = params.use_depth;
  model.flatten();
  return model;
}

void ForestModel::flatten() {
  const auto& rt = cv_->rtrees;
  const std::vector<cv::ml::DTrees::Node>& nodes = rt->getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = rt->getSplits();
  roots_.assign(rt->getRoots().begin(), rt->getRoots().end());
  // Class labels by class index: the header row of getVotes.
  cv::Mat votes;
  rt->getVotes(cv::Mat::zeros(1, forestFeatureCount(use_depth_), CV_32F), votes, 0);
  std::vector<int> labels(static_cast<std::size_t>(votes.cols));
  for (int k = 0; k < votes.cols; ++k) labels[static_cast<std::size_t>(k)] = votes.at<int>(0, k);
  nodes_.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    FlatNode& f = nodes_[i];
    f.left = n.left;
    f.right = n.right;
    if (n.split < 0) {
      f.feature = -1;
      f.threshold = 0.0F;
      f.seg_class = labels.at(static_cast<std::size_t>(n.classIdx));
    } else {
      // RTrees::predict follows `value <= c` for ordered variables (all of ours are).
      const auto& s = splits[static_cast<std::size_t>(n.split)];
      f.feature = s.varIdx;
      f.threshold = s.c;
      f.seg_class = -1;
    }
  }
}

std::array<float, 3> ForestModel::classShares(const float* features) const {
  std::array<int, 3> votes{0, 0, 0};
  for (const std::int32_t root : roots_) {
    std::int32_t n = root;
    while (nodes_[static_cast<std::size_t>(n)].feature >= 0) {
      const FlatNode& node = nodes_[static_cast<std::size_t>(n)];
      n = features[node.feature] <= node.threshold ? node.left : node.right;
    }
    ++votes[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(n)].seg_class)];
  }
  const float inv = 1.0F / static_cast<float>(roots_.size());
  return {votes[0] * inv, votes[1] * inv, votes[2] * inv};
}

int ForestModel::predictClass(const float* features) const {
  const auto s = classShares(features);
  int best = 0;
  for (int c = 1; c < 3; ++c)
    if (s[static_cast<std::size_t>(c)] > s[static_cast<std::size_t>(best)]) best = c;
  return best;
}

int ForestModel::predictClassWithOpenCv(const float* features) const {
  const cv::Mat sample(1, forestFeatureCount(use_depth_), CV_32F, const_cast<float*>(features));
  return static_cast<int>(cv_->rtrees->predict(sample));
}

void ForestModel::segment(const msgs::Image& rgb, const msgs::Image* depth, msgs::Image& classes,
                          msgs::Image& confidence) const {
  const ForestFeatureGrid grid = computeForestFeatures(rgb, depth, cell_px_, use_depth_);
  const int rows = grid.rows, cols = grid.cols, n = rows * cols;
  // Votes, one tree at a time over every cell: the tree stays in cache.
  std::vector<std::uint16_t> votes(static_cast<std::size_t>(n) * 3, 0);
  for (const std::int32_t root : roots_) {
    for (int i = 0; i < n; ++i) {
      const float* f = grid.values.data() + static_cast<std::size_t>(i) * grid.dims;
      std::int32_t k = root;
      while (nodes_[static_cast<std::size_t>(k)].feature >= 0) {
        const FlatNode& node = nodes_[static_cast<std::size_t>(k)];
        k = f[node.feature] <= node.threshold ? node.left : node.right;
      }
      ++votes[static_cast<std::size_t>(i) * 3 +
              static_cast<std::size_t>(nodes_[static_cast<std::size_t>(k)].seg_class)];
    }
  }
  const float inv_trees = 1.0F / static_cast<float>(roots_.size());
  std::vector<float> share(static_cast<std::size_t>(n) * 3);
  std::vector<std::uint8_t> best(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const std::uint16_t* vt = &votes[static_cast<std::size_t>(i) * 3];
    int b = 0;  // most votes, ties to the lower class (RTrees::predict)
    for (int c = 1; c < 3; ++c)
      if (vt[c] > vt[b]) b = c;
    best[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(b);
    for (int c = 0; c < 3; ++c) share[static_cast<std::size_t>(i) * 3 + c] = vt[c] * inv_trees;
  }

  // Pixels: the arg-max of the cell shares interpolated bilinearly between cell centres (cell c
  // is centred on pixel coordinate (c + 0.5) * cell_px, borders replicated, as cv::resize
  // INTER_LINEAR places them). Where the four surrounding cells agree, every convex combination
  // of their shares has the same arg-max, so only pixels between disagreeing cells are
  // interpolated. Confidence is the winning share of the pixel's own cell.
  const int w = static_cast<int>(rgb.width), h = static_cast<int>(rgb.height);
  struct Tap {
    int i0, i1;
    float t;
  };
  auto taps = [&](int extent, int cells) {
    std::vector<Tap> out(static_cast<std::size_t>(extent));
    for (int p = 0; p < extent; ++p) {
      const float g = (p + 0.5F) / static_cast<float>(cell_px_) - 0.5F;
      int i0 = static_cast<int>(std::floor(g));
      float t = g - static_cast<float>(i0);
      if (i0 < 0) {
        i0 = 0;
        t = 0.0F;
      }
      if (i0 >= cells - 1) {
        i0 = cells - 1;
        t = 0.0F;
      }
      out[static_cast<std::size_t>(p)] = {i0, std::min(i0 + 1, cells - 1), t};
    }
    return out;
  };
  const std::vector<Tap> tx = taps(w, cols), ty = taps(h, rows);
  classes = msgs::Image::make(rgb.width, rgb.height, msgs::encodings::k8UC1, rgb.header);
  confidence = msgs::Image::make(rgb.width, rgb.height, msgs::encodings::k32FC1, rgb.header);
  for (int v = 0; v < h; ++v) {
    const Tap& y = ty[static_cast<std::size_t>(v)];
    const int own_row = std::min(v / cell_px_, rows - 1);
    std::uint8_t* out = classes.row<std::uint8_t>(static_cast<std::uint32_t>(v));
    float* conf = confidence.row<float>(static_cast<std::uint32_t>(v));
    for (int u = 0; u < w; ++u) {
      const Tap& x = tx[static_cast<std::size_t>(u)];
      const int i00 = y.i0 * cols + x.i0, i01 = y.i0 * cols + x.i1, i10 = y.i1 * cols + x.i0,
                i11 = y.i1 * cols + x.i1;
      const std::uint8_t b00 = best[static_cast<std::size_t>(i00)];
      std::uint8_t cls = b00;
      if (b00 != best[static_cast<std::size_t>(i01)] || b00 != best[static_cast<std::size_t>(i10)] ||
          b00 != best[static_cast<std::size_t>(i11)]) {
        float s[3];
        for (int c = 0; c < 3; ++c) {
          const float top = share[i00 * 3 + c] + x.t * (share[i01 * 3 + c] - share[i00 * 3 + c]);
          const float bottom = share[i10 * 3 + c] + x.t * (share[i11 * 3 + c] - share[i10 * 3 + c]);
          s[c] = top + y.t * (bottom - top);
        }
        cls = 0;
        if (s[1] > s[0]) cls = 1;
        if (s[2] > s[cls]) cls = 2;
      }
      out[u] = cls;
      const int own = own_row * cols + std::min(u / cell_px_, cols - 1);
      conf[u] = share[static_cast<std::size_t>(own) * 3 + best[static_cast<std::size_t>(own)]];
    }
  }
}

void ForestModel::save(const std::string& path) const {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << kMetaNode << "{";
  fs << "format_version" << kFormatVersion;
  fs << "cell_px" << cell_px_;
  fs << "use_depth" << (use_depth_ ? 1 : 0);
  fs << "features" << forestFeatureNames(use_depth_);
  fs << "classes" << std::vector<std::string>{"obstacle", "traversable", "background"};
  fs << "}";
  fs << kForestNode << "{";
  cv_->rtrees->write(fs);
  fs << "}";
  writeFileAtomic(path, fs.releaseAndGetString());
}

ForestModel ForestModel::load(const std::string& path) {
  const std::string content = readFile(path);
  const std::string expected =
      "expected an orchard-bench forest model (write one with `orchard-bench train-segmenter`)";
  ForestModel model;
  try {
    cv::FileStorage fs(content,
                       cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    const cv::FileNode meta = fs[kMetaNode];
    if (meta.empty() || !meta.isMap())
      throw UserError(path + ": " + expected + ", found no '" + kMetaNode + "' node");
    const int version = static_cast<int>(meta["format_version"]);
    if (version != kFormatVersion)
      throw UserError(path + ": format_version: expected " + std::to_string(kFormatVersion) + ", got " +
                      std::to_string(version));
    model.cell_px_ = static_cast<int>(meta["cell_px"]);
    model.use_depth_ = static_cast<int>(meta["use_depth"]) != 0;
    if (model.cell_px_ < 1 || model.cell_px_ > 64)
      throw UserError(path + ": cell_px: expected 1..64, got " + std::to_string(model.cell_px_));
    std::vector<std::string> names;
    meta["features"] >> names;
    if (names != forestFeatureNames(model.use_depth_))
      throw UserError(
          path + ": features: the model was trained on other features than this build computes; retrain it");
    model.cv_ = std::make_unique<OpenCvForest>();
    model.cv_->rtrees = cv::ml::RTrees::create();
    const cv::FileNode forest = fs[kForestNode];
    if (forest.empty()) throw UserError(path + ": " + expected + ", found no '" + kForestNode + "' node");
    model.cv_->rtrees->read(forest);
    if (!model.cv_->rtrees->isTrained() || model.cv_->rtrees->getRoots().empty())
      throw UserError(path + ": forest: expected a trained random forest, got an empty one");
    if (model.cv_->rtrees->getVarCount() != forestFeatureCount(model.use_depth_))
      throw UserError(path + ": forest: expected " + std::to_string(forestFeatureCount(model.use_depth_)) +
                      " input features, got " + std::to_string(model.cv_->rtrees->getVarCount()));
  } catch (const cv::Exception& e) {
    throw UserError(path + ": " + expected + "; OpenCV cannot read it: " + firstLine(e.err));
  }
  model.flatten();
  return model;
}

}  // namespace ob::perception
