// libFuzzer target: the gene reader (TOML [genes]), with and without the safe-range check. Bad
// input may only throw std::invalid_argument.
#include <stdexcept>

#include "aibo/walk/gait_genes.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const bool safe : {true, false}) {
    try {
      wearlab::aibo::parse_gait_genes_toml(wearlab::fuzz::as_text(data, size), "fuzz.toml", safe);
    } catch (const std::invalid_argument&) {}
  }
  return 0;
}
