/* units.h: the exact factors between the core's inch-pound-second units and SI,
 * SI per inch-pound unit: the international inch, and the pound-force
 * (0.45359237 kg x 9.80665 m/s^2). Every SI factor of the column, state and
 * parameter tables (columns.c, states.c, schema.c) is one of these or a product
 * of them; lua/hyd/units.lua uses the same values with the same operations, so
 * both sides convert bit for bit alike. */
#ifndef HYD_UNITS_H
#define HYD_UNITS_H

#define HYD_M_PER_IN 0.0254
#define HYD_N_PER_LBF 4.4482216152605
#define HYD_PA_PER_PSI (HYD_N_PER_LBF / (HYD_M_PER_IN * HYD_M_PER_IN))
#define HYD_M3_PER_IN3 (HYD_M_PER_IN * HYD_M_PER_IN * HYD_M_PER_IN)

#endif
