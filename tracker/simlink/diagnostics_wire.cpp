#include "tracker/simlink/diagnostics_wire.hpp"

#include <string>

#include "tracker/protocol/byte_io.hpp"

namespace tracker::drivers {

namespace {

constexpr uint8_t kDiagnosticsVersion = 1;
constexpr uint32_t kMaxItems = 4096;  // armors per frame; more means corrupt data

class Writer : public protocol::ByteWriter {
 public:
  void vec3(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) f64(v[i]);
  }
  void mat3(const Eigen::Matrix3d& m) {
    for (int i = 0; i < 9; ++i) f64(m.data()[i]);
  }
};

// Bounds-checked reads; every failure names the offset it happened at (a read past the end
// throws protocol::ByteReadError, which decodeDiagnostics turns into its own error).
class Reader : public protocol::ByteReader {
 public:
  using protocol::ByteReader::ByteReader;
  bool flag() {
    const size_t at = pos();
    const uint8_t v = u8();
    if (v > 1) fail(at, "a flag (0 or 1), got " + std::to_string(v));
    return v == 1;
  }
  // An enum stored as a byte, at most max_value.
  template <typename E>
  E enumeration(uint8_t max_value, const char* what) {
    const size_t at = pos();
    const uint8_t v = u8();
    if (v > max_value)
      fail(at, std::string(what) + " code <= " + std::to_string(max_value) + ", got " +
                   std::to_string(v));
    return static_cast<E>(v);
  }
  uint32_t count() {
    const size_t at = pos();
    const uint32_t n = u32();
    if (n > kMaxItems)
      fail(at, "an item count <= " + std::to_string(kMaxItems) + ", got " + std::to_string(n));
    return n;
  }
  Eigen::Vector3d vec3() {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = f64();
    return v;
  }
  Eigen::Matrix3d mat3() {
    Eigen::Matrix3d m;
    for (int i = 0; i < 9; ++i) m.data()[i] = f64();
    return m;
  }
  void expectEnd() const {
    if (remaining() != 0)
      fail(pos(), "the end of the diagnostics, " + std::to_string(remaining()) + " bytes remain");
  }
  [[noreturn]] static void fail(size_t at, const std::string& expected) {
    throw DiagnosticsDecodeError("diagnostics byte " + std::to_string(at) + ": expected " +
                                 expected);
  }
};

void put(Writer& w, const ArmorDetection& d) {
  for (const cv::Point2f& p : d.keypoints) {
    w.f32(p.x);
    w.f32(p.y);
  }
  w.u8(static_cast<uint8_t>(d.color));
  w.u8(static_cast<uint8_t>(d.type));
  w.f32(d.confidence);
  w.i32(d.number);
}

ArmorDetection getDetection(Reader& r) {
  ArmorDetection d;
  for (cv::Point2f& p : d.keypoints) {
    p.x = r.f32();
    p.y = r.f32();
  }
  d.color = r.enumeration<Color>(1, "color");
  d.type = r.enumeration<ArmorType>(1, "armor type");
  d.confidence = r.f32();
  d.number = r.i32();
  return d;
}

void put(Writer& w, const SolvedArmor& s) {
  put(w, s.detection);
  w.vec3(s.pose.position_c);
  w.mat3(s.pose.R_c_armor);
  w.f64(s.pose.reprojection_error_px);
  const ArmorMeasurement& m = s.measurement;
  w.f64(m.t);
  w.vec3(m.position);
  w.mat3(m.covariance);
  w.f64(m.yaw);
  w.u8(static_cast<uint8_t>(m.type));
  w.i32(m.number);
}

SolvedArmor getSolved(Reader& r) {
  SolvedArmor s;
  s.detection = getDetection(r);
  s.pose.position_c = r.vec3();
  s.pose.R_c_armor = r.mat3();
  s.pose.reprojection_error_px = r.f64();
  ArmorMeasurement& m = s.measurement;
  m.t = r.f64();
  m.position = r.vec3();
  m.covariance = r.mat3();
  m.yaw = r.f64();
  m.type = r.enumeration<ArmorType>(1, "armor type");
  m.number = r.i32();
  return s;
}

void put(Writer& w, const PredictedArmor& p) {
  w.i32(p.id);
  w.vec3(p.position);
  w.vec3(p.velocity);
  w.f64(p.yaw);
  w.u8(p.yaw_known ? 1 : 0);
}

PredictedArmor getPredicted(Reader& r) {
  PredictedArmor p;
  p.id = r.i32();
  p.position = r.vec3();
  p.velocity = r.vec3();
  p.yaw = r.f64();
  p.yaw_known = r.flag();
  return p;
}

void put(Writer& w, const AimResult& a) {
  w.u8(a.valid ? 1 : 0);
  w.u8(static_cast<uint8_t>(a.ballistic_status));
  for (double v : {a.yaw, a.pitch, a.yaw_rate_ff, a.pitch_rate_ff}) w.f64(v);
  w.u8(a.fire ? 1 : 0);
  w.i32(a.armor_id);
  w.vec3(a.aim_point);
  for (double v : {a.flight_time, a.impact_time, a.facing_angle, a.distance, a.lateral_error,
                   a.vertical_error})
    w.f64(v);
}

AimResult getAim(Reader& r) {
  AimResult a;
  a.valid = r.flag();
  a.ballistic_status = r.enumeration<BallisticStatus>(
      static_cast<uint8_t>(BallisticStatus::NotConverged), "ballistic status");
  for (double* v : {&a.yaw, &a.pitch, &a.yaw_rate_ff, &a.pitch_rate_ff}) *v = r.f64();
  a.fire = r.flag();
  a.armor_id = r.i32();
  a.aim_point = r.vec3();
  for (double* v : {&a.flight_time, &a.impact_time, &a.facing_angle, &a.distance, &a.lateral_error,
                    &a.vertical_error})
    *v = r.f64();
  return a;
}

template <typename T>
void putAll(Writer& w, const std::vector<T>& items) {
  w.u32(static_cast<uint32_t>(items.size()));
  for (const T& item : items) put(w, item);
}

template <typename T, typename Get>
std::vector<T> getAll(Reader& r, Get get) {
  std::vector<T> items(r.count());
  for (T& item : items) item = get(r);
  return items;
}

FrameDiagnostics decodeFields(const uint8_t* data, size_t size) {
  Reader r(data, size);
  const uint8_t version = r.u8();
  if (version != kDiagnosticsVersion)
    Reader::fail(0, "diagnostics version " + std::to_string(kDiagnosticsVersion) + ", got " +
                        std::to_string(version));
  FrameDiagnostics diag;
  diag.t_capture_ns = r.i64();
  diag.t_imu_ns = r.i64();
  diag.attitude_valid = r.flag();
  const double w = r.f64(), x = r.f64(), y = r.f64(), z = r.f64();
  diag.q_nb = Eigen::Quaterniond(w, x, y, z);
  diag.detections = getAll<ArmorDetection>(r, getDetection);
  diag.targets = getAll<SolvedArmor>(r, getSolved);
  diag.predicted = getAll<PredictedArmor>(r, getPredicted);
  diag.estimator_initialized = r.flag();
  diag.estimator_reset = r.flag();
  diag.state = r.enumeration<TrackState>(static_cast<uint8_t>(TrackState::TempLost), "track state");
  if (r.flag()) diag.aim = getAim(r);
  StageTimesMs& t = diag.timing_ms;
  for (double* v : {&t.detect, &t.pnp, &t.filter, &t.aim, &t.total}) *v = r.f64();
  r.expectEnd();
  return diag;
}

}  // namespace

std::vector<uint8_t> encodeDiagnostics(const FrameDiagnostics& diag) {
  Writer w;
  w.u8(kDiagnosticsVersion);
  w.i64(diag.t_capture_ns);
  w.i64(diag.t_imu_ns);
  w.u8(diag.attitude_valid ? 1 : 0);
  for (double v : {diag.q_nb.w(), diag.q_nb.x(), diag.q_nb.y(), diag.q_nb.z()}) w.f64(v);
  putAll(w, diag.detections);
  putAll(w, diag.targets);
  putAll(w, diag.predicted);
  w.u8(diag.estimator_initialized ? 1 : 0);
  w.u8(diag.estimator_reset ? 1 : 0);
  w.u8(static_cast<uint8_t>(diag.state));
  w.u8(diag.aim ? 1 : 0);
  if (diag.aim) put(w, *diag.aim);
  const StageTimesMs& t = diag.timing_ms;
  for (double v : {t.detect, t.pnp, t.filter, t.aim, t.total}) w.f64(v);
  return w.take();
}

FrameDiagnostics decodeDiagnostics(const uint8_t* data, size_t size) {
  try {
    return decodeFields(data, size);
  } catch (const protocol::ByteReadError& e) {
    throw DiagnosticsDecodeError(std::string("diagnostics ") + e.what());
  }
}

}  // namespace tracker::drivers
