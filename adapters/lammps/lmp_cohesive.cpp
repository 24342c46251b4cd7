// adapters/lammps/lmp_cohesive.cpp: Debian's `lmp` with the cohesive/* pair styles added.
//
// The same command line as `lmp` (-in FILE, -log, -screen, -var NAME VALUE, ...; LAMMPS parses
// it), the same input language; runs under mpirun. The styles are registered between the
// construction of the LAMMPS instance and the reading of the input (register_styles.hpp).
#include <mpi.h>

#include "lammps_headers.hpp"
#include "input.h"
#include "register_styles.hpp"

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
