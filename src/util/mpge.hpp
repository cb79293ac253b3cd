#pragma once
// gamma of the paper's eq 1.16, MPGe = x / E_batt * gamma, for x in m and E_batt in J:
// 33.705 kWh per US gallon of gasoline * 3.6e6 J/kWh / 1609.344 m per mile = 75,395.9.
// Used by the powertrain (MPGe) and the reward (e = dMPGe/dt, eq 1.24).

namespace ecosim {
inline constexpr double kMpgeGamma = 33.705 * 3.6e6 / 1609.344;
}  // namespace ecosim
