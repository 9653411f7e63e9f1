// libFuzzer target: a scenario file through what every run reads before it starts: the loader
// (includes, top level, seeds, variants), each variant resolved and written back as YAML, and the
// simulator's sections (world, its size budget, sensors, localisation). Seed corpus: scenarios/.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "runner/scenario.hpp"
#include "sim/scenario_sections.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ob::test::writeInput(data, size, "fuzz_input.yaml");
  ob::test::expectOnlyUserErrors([&] {
    const ob::runner::Scenario s = ob::runner::Scenario::load(path);
    for (const auto& v : s.variants()) {
      const YAML::Node resolved = s.resolve(s.seeds().front(), v);
      (void)s.resolvedYaml(s.seeds().front(), v);
      (void)ob::sim::readSimScenario(s.paramsOf(resolved, v));
    }
  });
  return 0;
}
