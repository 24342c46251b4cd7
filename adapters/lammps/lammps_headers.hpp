// adapters/lammps/lammps_headers.hpp: the LAMMPS headers the adapter uses, in one place.
//
// Debian 12's liblammps-dev (LAMMPS 29 Sep 2021) ships 34 headers that include "fmt/format.h"
// but not the fmt library LAMMPS was built with (its bundled copy, compiled into
// liblammps.so). With Debian's libfmt-dev (fmt 9) the headers parse once `make_args_checked`,
// which fmt 9 removed, is declared again; it is only named inside LAMMPS's variadic message
// templates (Error::all(file, line, format, args...), utils::logmesg), which this adapter never
// instantiates: it always passes a std::string, so that the non-template Error::all and
// Error::one are chosen and no fmt type crosses into liblammps.so.
#pragma once

#include <fmt/format.h>

namespace fmt {
template <typename... Args, typename S>
auto make_args_checked(const S& /*format*/, const Args&... args) {
  return make_format_args(args...);
}
}  // namespace fmt

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"
