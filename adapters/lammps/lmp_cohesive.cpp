// adapters/lammps/lmp_cohesive.cpp: Debian's `lmp` with the cohesive/* pair styles added.
//
// The same command line as `lmp` (-in FILE, -log, -screen, -var NAME VALUE, ...; LAMMPS parses
// it), the same input language; runs under mpirun. The styles are registered between the
// construction of the LAMMPS instance and the reading of the input (register_styles.hpp), and
// again after every `clear` (below).
#include <mpi.h>

#include "lammps_headers.hpp"
#include "input.h"
#include "register_styles.hpp"

// `clear` deletes LAMMPS's Force object and makes a new one, whose table of pair styles holds
// LAMMPS's own styles only: the styles registered above would be gone, and a deck that starts
// with `clear` (as looping decks do) would stop at "Unrecognized pair style". This executable
// therefore defines Input::clear itself: it interposes the shared library's definition (the
// library calls it through its procedure linkage table, as it does every exported function),
// does what the library's does (LAMMPS 2021–2022: reject arguments, destroy, create,
// post_create) and then registers the styles again. A LAMMPS with the PLUGIN package restores
// its plugins the same way.
void LAMMPS_NS::Input::clear() {
  if (narg > 0) error->all(FLERR, std::string("Illegal clear command"));
  lmp->destroy();
  lmp->create();
  lmp->post_create();
  cohesive_lammps::register_styles(lmp);
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    LAMMPS_NS::LAMMPS lmp(argc, argv, MPI_COMM_WORLD);
    cohesive_lammps::register_styles(&lmp);
    lmp.input->file();
  }
  MPI_Finalize();
  return 0;
}
