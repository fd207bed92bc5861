/* resistance: Davis and Rockl curving resistance (see resistance.h). */
#include "resistance.h"

double
resistance_curve_per_weight(double radius_m)
{
	if (radius_m <= 0.0)
		return 0.0;
	if (radius_m >= 300.0)
		return 650.0 / (radius_m - 55.0) / 1000.0;
	return 500.0 / (radius_m - 30.0) / 1000.0;
}
