// cohesive/cohesive.hpp: everything the library offers, in one include.
#pragma once

#include "config.hpp"
#include "dmt_hertz.hpp"
#include "dmt_hooke_hysteretic.hpp"
#include "errors.hpp"
#include "jkr_hooke.hpp"
#include "material.hpp"
#include "math.hpp"
