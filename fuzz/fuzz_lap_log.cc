// libFuzzer target: the lap-log reader (CSV). Bad input may only throw std::invalid_argument.
#include <stdexcept>

#include "aibo/validation/lap_log.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    wearlab::aibo::read_lap_log(wearlab::fuzz::scratch_file(data, size, "laps.csv"));
  } catch (const std::invalid_argument&) {}
  return 0;
}
