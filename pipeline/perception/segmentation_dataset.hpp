#pragma once
// Reading an Ultralytics YOLO-seg dataset, as `orchard-bench dataset` writes it:
//   data.yaml                      names {0: obstacle, 1: traversable} (a list works too); its
//                                  `path:` is not read: the dataset is the folder given, so a
//                                  moved dataset reads, with or without (an old absolute) path:
//   images/<split>/<stem>.png      RGB
//   labels/<split>/<stem>.txt      one instance per row: <class> x1 y1 ... xn yn, normalised [0, 1]
//   masks/<split>/<stem>.png       8-bit msgs::Label ids (optional, preferred over polygons;
//                                  `orchard-bench dataset` writes the region-level ids of the
//                                  one ground truth, runner/dataset_writer.hpp)
//   depth/<split>/<stem>.png       16-bit depth [mm] (optional)
// The truth of a frame is the masks when present, otherwise the polygons rasterised (traversable
// first, obstacles over them, since an obstacle usually stands in front of the vegetation around
// it; each polygon filled even-odd, so bridged-in holes stay holes).

#include <map>
#include <string>
#include <vector>

#include "msgs/labels.hpp"
#include "pipeline/perception/forest_model.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::perception {

struct DatasetInfo {
  std::string root;
  std::map<int, msgs::SegClass> classes;  // YOLO class id -> the paper's class
};

//! Reads root/data.yaml. Throws UserError when it is missing or names neither an obstacle nor a
//! traversable class.
DatasetInfo readDatasetInfo(const std::string& root);
//! Stems of images/<split>/*.png (and .jpg), sorted; empty when the split does not exist.
std::vector<std::string> datasetStems(const DatasetInfo& info, const std::string& split);
//! One frame with its truth (8UC1 SegClass) and, when present, depth.
LabelledFrame loadDatasetFrame(const DatasetInfo& info, const std::string& split, const std::string& stem);
//! Rasterises YOLO-seg polygon rows (the text of a labels/*.txt file) into an 8UC1 SegClass
//! image, overlaps resolved as polygonInstances() resolves them (the smaller polygon on top);
//! `file` names the source in errors (FILE:LINE: ...).
msgs::Image rasterisePolygons(const std::string& text, const std::string& file, std::uint32_t width,
                              std::uint32_t height, const std::map<int, msgs::SegClass>& classes);
//! The ground-truth instances of YOLO-seg polygon rows: one per row of a class data.yaml maps to
//! obstacle or traversable, confidence 1. Overlaps are resolved as Ultralytics rasterises masks
//! (polygons2masks_overlap): drawn largest first, so the smaller instance owns the shared pixels;
//! an instance left with no pixel keeps an empty mask and still counts as truth.
std::vector<Instance> polygonInstances(const std::string& text, const std::string& file, std::uint32_t width,
                                       std::uint32_t height, const std::map<int, msgs::SegClass>& classes);
//! The instance truth of one frame of a width x height image: its polygons (labels/<split>/<stem>.txt)
//! when present, else annotateFrame() of its masks/ label image (no object ids: obstacles split by
//! label components). Throws UserError when neither exists or the mask has another size.
std::vector<Instance> loadDatasetInstances(const DatasetInfo& info, const std::string& split,
                                           const std::string& stem, std::uint32_t width,
                                           std::uint32_t height);

}  // namespace ob::perception
