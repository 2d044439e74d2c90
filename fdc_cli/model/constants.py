"""Physical constants of the FDC Beaver model (SI units)."""

G0 = 9.80665  # standard gravity [m/s^2]
R_EARTH = 6371020.0  # Earth radius used by FDC's gravity model [m]
T0 = 288.15  # sea-level temperature [K]
P0 = 101325.0  # sea-level pressure [Pa]
RHO0 = 1.225  # sea-level density [kg/m^3]
LAPSE_RATE = 0.0065  # troposphere temperature lapse rate [K/m]
R_AIR = 287.053  # gas constant of air [J/(kg K)]
GAMMA_AIR = 1.4  # ratio of specific heats
SUTHERLAND_BETA = 1.458e-6  # Sutherland's constant [kg/(m s K^0.5)]
SUTHERLAND_S = 110.4  # Sutherland temperature [K]
TROPOPAUSE = 11000.0  # upper limit of the troposphere model [m]

# FDC's air-data constants (AIRDATA1-3, spec 03 §3.2), which reproduce its published numbers
AIRDATA_GAMMA_R = 401.8743  # gamma * R for air [m^2/(s^2 K)]
AIRDATA_TWO_OVER_RHO0 = 1.63265  # 2 / rho0 [m^3/kg] of the equivalent airspeed
AIRDATA_SEVEN_P0_OVER_RHO0 = 579000.0  # 7 p0 / rho0 [m^2/s^2] of the calibrated airspeed
