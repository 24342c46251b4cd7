// cohesive/cohesive.hpp: everything the library offers, in one include (needs Eigen; and GSL
// for collision.hpp, which is therefore NOT included here: include it yourself and link
// cohesive::collision).
#pragma once

#include "batch.hpp"
#include "coarse_graining.hpp"
#include "config.hpp"
#include "contact.hpp"
#include "coulomb.hpp"
#include "dmt_hertz.hpp"
#include "dmt_hooke_hysteretic.hpp"
#include "errors.hpp"
#include "exponent_fit.hpp"
#include "geometry.hpp"
#include "jkr.hpp"
#include "jkr_hooke.hpp"
#include "material.hpp"
#include "normal_law.hpp"
#include "pair_law.hpp"
#include "pairs.hpp"
#include "math.hpp"
#include "rheology.hpp"
#include "rolling.hpp"
#include "scaling.hpp"
#include "tangential.hpp"
#include "twisting.hpp"
