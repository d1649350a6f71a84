// .tir property files (tire_io::parse_tire_data, the path of `--tire x.tir`): refused with
// a TireFileError, or accepted and meeting tire_contract.hpp.
#include <string>

#include "deckhand/tire_io/tire_loader.hpp"
#include "fuzz_support.hpp"
#include "tire_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  deckhand::fuzz::expect_only<>([&] {
    using deckhand::tire_io::TireFileFormat;
    deckhand::fuzz::check_accepted_tire(deckhand::tire_io::parse_tire_data(text, "fuzz.tir", TireFileFormat::kTir));
  });
  return 0;
}
