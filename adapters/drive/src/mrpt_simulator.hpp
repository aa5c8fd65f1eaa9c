// Private: the MRPT simulator's factory (mrpt_simulator.cpp, built with MRPT only).
#pragma once

#include <memory>

#include "homotopath/drive/simulator.hpp"

namespace homotopath::drive::detail {

std::unique_ptr<DiffDriveSimulator> make_mrpt_simulator(const SimulatorOptions& options);

}  // namespace homotopath::drive::detail
