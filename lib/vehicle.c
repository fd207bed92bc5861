/* vehicle: static equilibrium of one car in closed form (see vehicle.h). */
#include <math.h>

#include "vehicle.h"

void
vehicle_statics(const struct vehicle_params *p, double hertz_c, double g_mps2,
    struct vehicle_statics *s)
{
	s->mass_kg = p->body_mass_kg + 2.0 * p->frame_mass_kg + 4.0 * p->wheelset_mass_kg;
	s->secondary_preload_N = 0.5 * p->body_mass_kg * g_mps2;
	s->primary_preload_N = 0.5 * (p->frame_mass_kg + 0.5 * p->body_mass_kg) * g_mps2;
	s->wheel_load_N = s->primary_preload_N + p->wheelset_mass_kg * g_mps2;
	s->secondary_defl_m = s->secondary_preload_N / p->secondary_vert_k_Npm;
	s->primary_defl_m = s->primary_preload_N / p->primary_vert_k_Npm;
	/* N = 2*C_H*delta^1.5 */
	s->hertz_defl_m = pow(s->wheel_load_N / (2.0 * hertz_c), 2.0 / 3.0);
	s->rotary_mass_kg = 4.0 * p->wheelset_spin_inertia_kgm2 /
	    (p->wheel_radius_m * p->wheel_radius_m);
}
