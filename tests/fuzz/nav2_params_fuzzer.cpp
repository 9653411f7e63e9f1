// libFuzzer target: a Nav2 params file through the costmap stacks the pipeline builds from it
// (local_costmap and global_costmap: every layer's parameters, plugin types, sizes). Seed corpus:
// assets/params/ and scenarios/params/.
#include <cstddef>
#include <cstdint>

#include "common/yaml_params.hpp"
#include "fuzz_support.hpp"
#include "pipeline/costmap/costmap_stack.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ob::test::writeInput(data, size, "fuzz_params.yaml");
  ob::test::expectOnlyUserErrors([&] {
    const ob::YamlParams root = ob::YamlParams::loadFile(path);
    for (const char* node : {"local_costmap", "global_costmap"}) {
      if (root.has(node)) (void)ob::costmap::CostmapStack::fromParams(root, node);
    }
  });
  return 0;
}
