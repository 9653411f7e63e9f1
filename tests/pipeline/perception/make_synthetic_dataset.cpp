// make_synthetic_dataset ROOT [TRAIN_FRAMES VAL_FRAMES WIDTH HEIGHT]: writes procedural labelled
// frames (synthetic_scene.hpp) as a YOLO-seg dataset with masks and depth, for the CLI tests
// and for trying train-segmenter / segment before the simulator's dataset exists.
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "tests/pipeline/perception/synthetic_scene.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_synthetic_dataset ROOT [TRAIN_FRAMES VAL_FRAMES WIDTH HEIGHT]\n";
    return 2;
  }
  const std::string root = argv[1];
  const int train = argc > 2 ? std::atoi(argv[2]) : 16;
  const int val = argc > 3 ? std::atoi(argv[3]) : 6;
  ob::test::SyntheticSceneParams params;
  if (argc > 5) {
    params.width = static_cast<std::uint32_t>(std::atoi(argv[4]));
    params.height = static_cast<std::uint32_t>(std::atoi(argv[5]));
  }
  std::filesystem::remove_all(root);
  ob::test::writeSyntheticDataset(root, "train", params, 1000, train, true);
  ob::test::writeSyntheticDataset(root, "val", params, 5000, val, true);
  std::cout << "wrote " << train << " + " << val << " frames to " << root << "\n";
  return 0;
}
