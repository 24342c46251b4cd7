// adapters/lammps/contact_history_fix.hpp: per-contact history for the cohesive/* pair styles.
//
// `fix ID all cohesive/history W` (created by the pair style, not by the user) keeps W doubles of
// history (W set again by the pair style at each init) for every pair of the pair style's neighbour list, and carries them across
// re-neighbouring, atom sorting, migration between ranks and restart files, as LAMMPS's own
// FixNeighHistory does for pair granular (whose header Debian's liblammps-dev does not ship):
//
//   between re-neighbourings   the pairs of the pair style's half list are numbered in list
//                              order (first() and second() hold the atoms i and j of each slot,
//                              the pair loops run over the slots), and value k of
//                              the history of slot s is field(k)[s]: the fields as arrays, as
//                              the batch kernels read them (pair_kernels.hpp);
//   pre_exchange (and post_run) every non-zero history is copied to per-atom partner lists:
//                              atom i gets (tag_j, h), and atom j, when it is owned here, gets
//                              (tag_i, h reversed), the history of (j, i);
//   exchange, sort, restart    the partner lists travel with their atoms (grow_arrays,
//                              copy_arrays, pack_exchange/unpack_exchange, pack_restart);
//   post_neighbor              each pair (i, j) of the new list looks up tag_j in i's partner
//                              list; a pair not found starts from a zero (fresh) history.
// Reversal: value k of the history of (j, i) is reversal[k] times that of (i, j) (−1 for a
// tangential spring, which points the other way, +1 for a scalar such as the hysteretic δ_0).
//
// newton off: a pair whose j is a ghost is in the lists of both ranks that own i and j, each
// rank integrates the same history for its own atom, and no communication of histories is
// needed. newton on: such a pair is in one rank's list only; pre_exchange files its history with
// i and with the ghost j, and a reverse communication (variable size, as FixNeighHistory's
// pre_exchange_newton) appends the ghosts' entries to the lists of the ranks that own them.
// A fix that adds, deletes or migrates atoms in pre_exchange (fix pour, deposit, balance) must
// come after this one in the fix list (checked at init): this fix is created with the pair style.
// A periodic box must be wider than twice the pair cutoff, so that i never meets two images of
// the same partner (the partner is identified by its tag alone).
#pragma once

#include <cstddef>
#include <vector>

#include "lammps_headers.hpp"

namespace cohesive_lammps {

class contact_history_fix : public LAMMPS_NS::Fix {
 public:
  static constexpr const char* style_name = "cohesive/history";

  contact_history_fix(LAMMPS_NS::LAMMPS* host, int narg, char** arg);
  ~contact_history_fix() override;

  /// Called by the pair style in its init_style: the list to follow and the reversal signs,
  /// one per double of a history (their number is the width: the fix takes it, and where it
  /// differs from the width it held, e.g. pair_coeff's rolling or twisting parts changed
  /// between runs, the stored histories are dropped with a warning).
  void attach(LAMMPS_NS::Pair* pair, const std::vector<double>& reversal);

  /// Value k of every slot's history.
  double* field(int k) noexcept { return values_.data() + static_cast<std::size_t>(k) * slots_; }
  /// The history of slot s into h[0 … W − 1], and back.
  void load(std::size_t s, double* h) const noexcept {
    for (std::size_t k = 0; k < static_cast<std::size_t>(width_); ++k) h[k] = values_[k * slots_ + s];
  }
  void store(std::size_t s, const double* h) noexcept {
    for (std::size_t k = 0; k < static_cast<std::size_t>(width_); ++k) values_[k * slots_ + s] = h[k];
  }
  /// The same for a width W known when compiled (W = width()): the pair styles' inner loops.
  template <int W>
  void load(std::size_t s, double* h) const noexcept {
    const double* value = values_.data() + s;
    for (std::size_t k = 0; k < static_cast<std::size_t>(W); ++k) h[k] = value[k * slots_];
  }
  template <int W>
  void store(std::size_t s, const double* h) noexcept {
    double* value = values_.data() + s;
    for (std::size_t k = 0; k < static_cast<std::size_t>(W); ++k) value[k * slots_] = h[k];
  }
  /// The slots (pairs of the list), and atoms i and j of each.
  std::size_t slots() const noexcept { return slots_; }
  const int* first() const noexcept { return first_.data(); }
  const int* second() const noexcept { return second_.data(); }
  int width() const noexcept { return width_; }
  /// The step of the neighbour list the slots are aligned with (neighbor->lastcall then).
  LAMMPS_NS::bigint aligned_with() const noexcept { return aligned_with_; }

  int setmask() override;
  void init() override;
  void setup_post_neighbor() override { post_neighbor(); }
  void pre_exchange() override;
  void post_neighbor() override;
  void post_run() override { pre_exchange(); }

  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  void set_arrays(int i) override;
  int pack_exchange(int i, double* buf) override;
  int pack_reverse_comm_size(int n, int first) override;
  int pack_reverse_comm(int n, int first, double* buf) override;
  void unpack_reverse_comm(int n, int* owners, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int nlocal) override;
  int maxsize_restart() override;
  double memory_usage() override;

 private:
  /// Doubles one partner takes in a partner list: the partner's tag, then W values.
  std::size_t entry_size() const noexcept { return static_cast<std::size_t>(width_) + 1; }
  std::size_t partner_count(int i) const noexcept {
    return partners_[static_cast<std::size_t>(i)].size() / entry_size();
  }
  void add_partner(int i, double partner_tag, const double* h, bool reversed);
  void reshape(int width);

  int width_ = 0;
  LAMMPS_NS::Pair* pair_ = nullptr;
  std::vector<double> reversal_;
  std::vector<std::vector<double>> partners_;  // per atom: (tag, W values) per partner
  std::vector<double> values_;                 // W fields of slots_ values
  std::vector<int> first_, second_;            // per slot: atoms i and j
  std::size_t slots_ = 0;
  int nlocal_neigh_ = 0;                       // atom->nlocal when the list was built
  int nall_neigh_ = 0;                         // owned + ghost atoms then
  bool newton_ = false;                        // newton on for pairs
  LAMMPS_NS::bigint aligned_with_ = -1;        // neighbor->lastcall at post_neighbor
};

}  // namespace cohesive_lammps
