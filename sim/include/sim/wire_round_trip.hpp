// What the wire protocol does to values: IMU samples and aim commands cross it as float32.
// The in-process link passes its traffic through the same conversions, so it feeds the
// tracker exactly what the robot binary (and `--tracker exe:`) receives.
#pragma once

#include "tracker/protocol/conversions.hpp"
#include "tracker/protocol/messages.hpp"
#include "tracker/types.hpp"

namespace sim {

tracker::protocol::ImuSampleMessage toImuSampleMessage(const tracker::ImuSample& sample);
tracker::ImuSample throughWire(const tracker::ImuSample& sample);
tracker::AimCommand fromWire(const tracker::protocol::AimCommandMessage& message);
tracker::AimCommand throughWire(const tracker::AimCommand& command);

}  // namespace sim
