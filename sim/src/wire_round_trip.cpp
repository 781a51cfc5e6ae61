#include "sim/wire_round_trip.hpp"

namespace sim {

namespace proto = tracker::protocol;

proto::ImuSampleMessage toImuSampleMessage(const tracker::ImuSample& s) {
  proto::ImuSampleMessage m;
  m.t_ns = s.t_ns;
  for (int i = 0; i < 3; ++i) {
    m.gyro[i] = static_cast<float>(s.gyro[i]);
    m.accel[i] = static_cast<float>(s.accel[i]);
  }
  return m;
}

tracker::ImuSample throughWire(const tracker::ImuSample& sample) {
  return proto::toImuSample(toImuSampleMessage(sample), 0);
}

tracker::AimCommand fromWire(const proto::AimCommandMessage& message) { return proto::toAimCommand(message); }

tracker::AimCommand throughWire(const tracker::AimCommand& command) {
  return fromWire(proto::toAimCommandMessage(command));
}

}  // namespace sim
