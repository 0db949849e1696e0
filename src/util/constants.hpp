#pragma once
// Mathematical constants, named once.
namespace polydem {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;  // one degree in radians

}  // namespace polydem
