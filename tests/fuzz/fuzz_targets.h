#pragma once
/// \file fuzz_targets.h
/// The fuzz targets' entry functions: each takes arbitrary bytes, feeds them to one input path of the
/// tools exactly as the tools would, and returns 0. A bad input must end in one of the project's
/// reported errors (gw::InputError, gw::IoError, gw::NumericalError: exit 2, 3, 4); anything else — a
/// crash, a sanitizer report, another exception — escapes and is a defect. The libFuzzer binaries
/// (fuzz_main.cpp, GW_BUILD_FUZZERS=ON) and the corpus replay test (fuzz_replay.cpp) call the same
/// functions (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <string>

namespace gw::fuzz {

/// Scene text (TOML; lines "#set key=value" are also applied as --set overrides): the validation of
/// dem_run (dem::setup_from_scene with prepare = false and a small memory limit) and of continuum_wave
/// (continuum::column_from_scene without a stiffness file, then its unknown-key check).
int scene(const std::uint8_t* data, std::size_t size);

/// The bytes of a run.h5, opened in memory: the probe series (root and the first sweep group) and the
/// contact fabric, as wave_report and stiffness_from_fabric read them.
int run_h5(const std::uint8_t* data, std::size_t size);

/// The bytes of a stiffness.h5, opened in memory: wave_report's summary reader and continuum_wave's
/// material reader (column_from_scene on a fixed periodic column scene, both tensors).
int stiffness_h5(const std::uint8_t* data, std::size_t size);

/// The bytes of a continuum.h5 (the /probes schema of run.h5), opened in memory: the probe series and
/// its layer signals.
int continuum_h5(const std::uint8_t* data, std::size_t size);

/// The entry function named `name` ("scene", "run_h5", "stiffness_h5", "continuum_h5"); nullptr if none.
using Entry = int (*)(const std::uint8_t*, std::size_t);
Entry entry(const std::string& name);

}  // namespace gw::fuzz
