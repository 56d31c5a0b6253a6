// Rigid transforms in float, with Drake's monogram notation.
//
// `X_WB` is the pose of frame B in frame W: it maps a point measured in B to
// the same point measured in W, `p_WQ = X_WB * p_BQ`. Poses compose by
// matching inner frames: `X_WC = X_WB * X_BC`; `X_BW = X_WB.Inverse()`.
//
//   const Pose X_WB = Pose::FromRpy(0, 0, kPi / 2, {0.6f, 0, 0});
//   const Vector3 p_WS = X_WB * Vector3{0.1f, 0, 0};
#ifndef VAMRMP_GEOMETRY_POSE_H_
#define VAMRMP_GEOMETRY_POSE_H_

#include <cmath>

namespace vamrmp {

struct Vector3 {
  float x = 0, y = 0, z = 0;

  friend Vector3 operator+(const Vector3& a, const Vector3& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
  }
  friend Vector3 operator-(const Vector3& a, const Vector3& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
  }
  friend Vector3 operator*(float s, const Vector3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend bool operator==(const Vector3& a, const Vector3& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
  float Dot(const Vector3& b) const { return x * b.x + y * b.y + z * b.z; }
  Vector3 Cross(const Vector3& b) const {
    return {y * b.z - z * b.y, z * b.x - x * b.z, x * b.y - y * b.x};
  }
  float SquaredNorm() const { return Dot(*this); }
  float Norm() const { return std::sqrt(SquaredNorm()); }
};
static_assert(sizeof(Vector3) == 3 * sizeof(float), "Vector3 is packed");

// A rotation matrix, row-major: r[i][j] is row i, column j. `R_AB` maps
// directions measured in B to directions measured in A.
struct Rotation3 {
  float r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

  static Rotation3 Identity() { return {}; }
  static Rotation3 RotX(float a) {
    const float c = std::cos(a), s = std::sin(a);
    return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  }
  static Rotation3 RotY(float a) {
    const float c = std::cos(a), s = std::sin(a);
    return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  }
  static Rotation3 RotZ(float a) {
    const float c = std::cos(a), s = std::sin(a);
    return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
  // k quarter turns about z (any sign), with exact entries 0 and +-1:
  // RotZ(k * kPi / 2) is ~4e-8 off them in float, which is enough to make
  // an axis-aligned obstacle a general one in a robot's frame (the
  // kernels' aligned arithmetic needs exact zeros).
  static Rotation3 QuarterTurnsZ(int k) {
    static constexpr float kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};
    const int i = ((k % 4) + 4) % 4;
    const float c = kCos[i], s = kSin[i];
    return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
  // A half turn about x (y and z flip), with exact entries: RotX(kPi) is
  // ~9e-8 off them in float (and std::cos(kPi) is not -1 in every libm).
  static Rotation3 HalfTurnX() { return {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}}; }
  // Extrinsic roll-pitch-yaw: RotZ(yaw) * RotY(pitch) * RotX(roll).
  static Rotation3 FromRpy(float roll, float pitch, float yaw) {
    return RotZ(yaw) * RotY(pitch) * RotX(roll);
  }

  Vector3 operator*(const Vector3& v) const {
    return {r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z,
            r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
            r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z};
  }
  friend Rotation3 operator*(const Rotation3& a, const Rotation3& b) {
    Rotation3 m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        m.r[i][j] = a.r[i][0] * b.r[0][j] + a.r[i][1] * b.r[1][j] + a.r[i][2] * b.r[2][j];
      }
    }
    return m;
  }
  Rotation3 Transpose() const {
    Rotation3 m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m.r[i][j] = r[j][i];
    }
    return m;
  }
  Vector3 Column(int j) const { return {r[0][j], r[1][j], r[2][j]}; }
};
static_assert(sizeof(Rotation3) == 9 * sizeof(float), "Rotation3 is packed");

class Pose {
 public:
  Pose() = default;
  Pose(const Rotation3& R_AB, const Vector3& p_AB) : R_(R_AB), p_(p_AB) {}

  static Pose Identity() { return {}; }
  static Pose FromTranslation(const Vector3& p) { return {Rotation3::Identity(), p}; }
  static Pose FromRpy(float roll, float pitch, float yaw, const Vector3& p) {
    return {Rotation3::FromRpy(roll, pitch, yaw), p};
  }

  const Rotation3& rotation() const { return R_; }
  const Vector3& translation() const { return p_; }

  // p_AQ = X_AB * p_BQ.
  Vector3 operator*(const Vector3& p_BQ) const { return R_ * p_BQ + p_; }
  // X_AC = X_AB * X_BC.
  friend Pose operator*(const Pose& X_AB, const Pose& X_BC) {
    return {X_AB.R_ * X_BC.R_, X_AB.R_ * X_BC.p_ + X_AB.p_};
  }
  // Directions are rotated, not translated.
  Vector3 RotateVector(const Vector3& v_B) const { return R_ * v_B; }
  Pose Inverse() const {
    const Rotation3 Rt = R_.Transpose();
    return {Rt, -1.0f * (Rt * p_)};
  }

 private:
  Rotation3 R_;
  Vector3 p_;
};
static_assert(sizeof(Pose) == 12 * sizeof(float), "Pose is 48 bytes: rotation then translation");

inline constexpr float kPi = 3.14159265358979323846f;

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_POSE_H_
