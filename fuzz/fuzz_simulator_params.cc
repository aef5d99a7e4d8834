// libFuzzer target: the simulator parameter reader (params TOML). Bad input may only throw
// std::invalid_argument.
#include <stdexcept>

#include "aibo/sim/simulated_robot.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    wearlab::aibo::load_simulator_params(wearlab::fuzz::scratch_file(data, size, "params.toml"));
  } catch (const std::invalid_argument&) {}
  return 0;
}
