// adapters/lammps/contact_history_fix.cpp: see contact_history_fix.hpp.
#include "contact_history_fix.hpp"

#include <algorithm>
#include <string>

namespace cohesive_lammps {

namespace {
std::size_t as_size(int n) { return static_cast<std::size_t>(n); }
int as_int(std::size_t n) { return static_cast<int>(n); }
}  // namespace

contact_history_fix::contact_history_fix(LAMMPS_NS::LAMMPS* host, int narg, char** arg)
    : LAMMPS_NS::Fix(host, narg, arg) {
  if (narg != 4) error->all(FLERR, std::string("Illegal fix cohesive/history command"));
  width_ = LAMMPS_NS::utils::inumeric(FLERR, arg[3], false, host);
  if (width_ < 1) error->all(FLERR, std::string("fix cohesive/history needs a width >= 1"));
  reversal_.assign(as_size(width_), 1.0);
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange_dynamic = 1;
  maxexchange = 1;
  comm_reverse = 1;  // (newton on: variable-size reverse communication, pack_reverse_comm_size)
  grow_arrays(atom->nmax);
  atom->add_callback(LAMMPS_NS::Atom::GROW);
  atom->add_callback(LAMMPS_NS::Atom::RESTART);
}

contact_history_fix::~contact_history_fix() {
  atom->delete_callback(id, LAMMPS_NS::Atom::GROW);
  atom->delete_callback(id, LAMMPS_NS::Atom::RESTART);
}

void contact_history_fix::attach(LAMMPS_NS::Pair* pair, const std::vector<double>& reversal) {
  pair_ = pair;
  if (reversal.size() != as_size(width_)) reshape(as_int(reversal.size()));
  reversal_ = reversal;
}

// The pair style's parts changed (pair_coeff named other rolling or twisting models between
// runs, or a restart file was written with others): the values of the stored histories mean
// other things now, so the contacts start afresh, with a warning where some were held.
void contact_history_fix::reshape(int width) {
  int held = 0;
  for (const std::vector<double>& list : partners_) held |= list.empty() ? 0 : 1;
  int anywhere = 0;
  MPI_Allreduce(&held, &anywhere, 1, MPI_INT, MPI_MAX, world);
  if (anywhere != 0 && comm->me == 0)
    error->warning(FLERR, "fix cohesive/history: the pair style's history width changed from " +
                              std::to_string(width_) + " to " + std::to_string(width) +
                              " (its rolling or twisting parts changed): the contacts' "
                              "histories start afresh");
  for (std::vector<double>& list : partners_) list.clear();
  width_ = width;
  values_.clear();
  slots_ = 0;
  first_.clear();
  second_.clear();
  aligned_with_ = -1;
}

int contact_history_fix::setmask() {
  return LAMMPS_NS::FixConst::PRE_EXCHANGE | LAMMPS_NS::FixConst::POST_NEIGHBOR |
         LAMMPS_NS::FixConst::POST_RUN;
}

void contact_history_fix::init() {
  if (atom->tag_enable == 0)
    error->all(FLERR, std::string("fix cohesive/history needs atom IDs"));
  if (pair_ == nullptr)
    error->all(FLERR, std::string("fix cohesive/history is created by a cohesive/* pair style"));
  newton_ = force->newton_pair != 0;
  // Like FixNeighHistory: the histories are filed with their atoms in pre_exchange, which must
  // see the atoms (owned and ghost) the neighbour list was built with: a fix that adds,
  // deletes or migrates atoms in its pre_exchange (fix pour, fix deposit, fix evaporate, fix
  // balance) must come after this one, i.e. be defined after the pair style.
  for (int k = 0; k < modify->nfix; ++k) {
    if (modify->fix[k] == this) break;
    if ((modify->fmask[k] & LAMMPS_NS::FixConst::PRE_EXCHANGE) != 0)
      error->all(FLERR, std::string("fix ") + modify->fix[k]->id + " (" + modify->fix[k]->style +
                            ") acts in pre_exchange before fix cohesive/history: define it "
                            "after the cohesive pair style");
  }
}

void contact_history_fix::add_partner(int i, double partner_tag, const double* h, bool reversed) {
  std::vector<double>& list = partners_[as_size(i)];
  list.push_back(partner_tag);
  for (std::size_t k = 0; k < as_size(width_); ++k)
    list.push_back(reversed ? reversal_[k] * h[k] : h[k]);
}

void contact_history_fix::pre_exchange() {
  if (pair_ == nullptr || pair_->list == nullptr || aligned_with_ < 0) return;
  const LAMMPS_NS::tagint* tag = atom->tag;
  const int nlocal = atom->nlocal;
  // newton off: a pair (i, j) with a ghost j is in the lists of both ranks, each files it with
  // its own atom. newton on: it is in one list only, which files it with i and with the ghost
  // j; the reverse communication then hands the ghosts' entries to the ranks that own them.
  const int filed = newton_ ? nall_neigh_ : nlocal_neigh_;
  for (int i = 0; i < std::max({nlocal, nlocal_neigh_, filed}); ++i) partners_[as_size(i)].clear();
  std::vector<double> h(as_size(width_));
  for (std::size_t slot = 0; slot < slots_; ++slot) {
    load(slot, h.data());
    if (std::all_of(h.begin(), h.end(), [](double x) { return x == 0.0; })) continue;
    const int i = first_[slot], j = second_[slot];
    add_partner(i, static_cast<double>(tag[j]), h.data(), false);
    if (j < filed) add_partner(j, static_cast<double>(tag[i]), h.data(), true);
  }
  if (newton_) {
    comm->reverse_comm_fix_variable(this);
    for (int i = nlocal_neigh_; i < nall_neigh_; ++i) partners_[as_size(i)].clear();
  }
  std::size_t most = 0;
  for (int i = 0; i < nlocal_neigh_; ++i) most = std::max(most, partner_count(i));
  maxexchange = 1 + as_int(most * entry_size());
}

// The reverse communication of newton on: the entries filed with ghost atoms first … first + n
// − 1, each as its count then its entries, appended to the owners' lists.
int contact_history_fix::pack_reverse_comm_size(int n, int first) {
  std::size_t size = 0;
  for (int i = first; i < first + n; ++i) size += 1 + partners_[as_size(i)].size();
  return as_int(size);
}

int contact_history_fix::pack_reverse_comm(int n, int first, double* buf) {
  std::size_t m = 0;
  for (int i = first; i < first + n; ++i) {
    const std::vector<double>& list = partners_[as_size(i)];
    buf[m++] = static_cast<double>(partner_count(i));
    std::copy(list.begin(), list.end(), buf + m);
    m += list.size();
  }
  return as_int(m);
}

void contact_history_fix::unpack_reverse_comm(int n, int* owners, double* buf) {
  std::size_t m = 0;
  for (int k = 0; k < n; ++k) {
    const std::size_t count = static_cast<std::size_t>(buf[m++]) * entry_size();
    std::vector<double>& list = partners_[as_size(owners[k])];
    list.insert(list.end(), buf + m, buf + m + count);
    m += count;
  }
}

void contact_history_fix::post_neighbor() {
  const LAMMPS_NS::NeighList* list = pair_->list;
  const LAMMPS_NS::tagint* tag = atom->tag;
  nlocal_neigh_ = atom->nlocal;
  nall_neigh_ = atom->nlocal + atom->nghost;
  aligned_with_ = neighbor->lastcall;
  slots_ = 0;
  for (int ii = 0; ii < list->inum; ++ii) slots_ += as_size(list->numneigh[list->ilist[ii]]);
  first_.resize(slots_);
  second_.resize(slots_);
  values_.assign(slots_ * as_size(width_), 0.0);
  std::size_t slot = 0;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int* jlist = list->firstneigh[i];
    const std::vector<double>& known = partners_[as_size(i)];
    for (int jj = 0; jj < list->numneigh[i]; ++jj, ++slot) {
      const int j = jlist[jj] & NEIGHMASK;
      first_[slot] = i;
      second_[slot] = j;
      const double partner_tag = static_cast<double>(tag[j]);
      for (std::size_t e = 0; e < known.size(); e += entry_size()) {
        if (known[e] != partner_tag) continue;
        store(slot, known.data() + e + 1);
        break;
      }
    }
  }
}

void contact_history_fix::grow_arrays(int nmax) { partners_.resize(as_size(nmax)); }

void contact_history_fix::copy_arrays(int i, int j, int /*delflag*/) {
  partners_[as_size(j)] = partners_[as_size(i)];
}

void contact_history_fix::set_arrays(int i) { partners_[as_size(i)].clear(); }

int contact_history_fix::pack_exchange(int i, double* buf) {
  const std::vector<double>& list = partners_[as_size(i)];
  buf[0] = static_cast<double>(partner_count(i));
  std::copy(list.begin(), list.end(), buf + 1);
  return 1 + as_int(list.size());
}

int contact_history_fix::unpack_exchange(int nlocal, double* buf) {
  const std::size_t n = static_cast<std::size_t>(buf[0]) * entry_size();
  partners_[as_size(nlocal)].assign(buf + 1, buf + 1 + n);
  return 1 + as_int(n);
}

// Restart record of one atom: its length (LAMMPS's convention for atom->extra), the partner
// count, the width of each history (which pair_coeff's parts fix), then the partner entries.
int contact_history_fix::pack_restart(int i, double* buf) {
  const std::vector<double>& list = partners_[as_size(i)];
  buf[1] = static_cast<double>(partner_count(i));
  buf[2] = static_cast<double>(width_);
  std::copy(list.begin(), list.end(), buf + 3);
  const int n = 3 + as_int(list.size());
  buf[0] = n;
  return n;
}

void contact_history_fix::unpack_restart(int nlocal, int nth) {
  const double* record = atom->extra[nlocal];
  std::size_t m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<std::size_t>(record[m]);
  // the width the file was written with (attach compares it with the pair style's)
  width_ = static_cast<int>(record[m + 2]);
  const std::size_t n = static_cast<std::size_t>(record[m + 1]) * entry_size();
  partners_[as_size(nlocal)].assign(record + m + 3, record + m + 3 + n);
}

int contact_history_fix::size_restart(int nlocal) { return 3 + as_int(partners_[as_size(nlocal)].size()); }

int contact_history_fix::maxsize_restart() {
  int most = 0;
  for (int i = 0; i < atom->nlocal; ++i) most = std::max(most, size_restart(i));
  int global = 0;
  MPI_Allreduce(&most, &global, 1, MPI_INT, MPI_MAX, world);
  return global;
}

double contact_history_fix::memory_usage() {
  double bytes = static_cast<double>(values_.capacity() * sizeof(double) +
                                     (first_.capacity() + second_.capacity()) * sizeof(int));
  for (const std::vector<double>& list : partners_)
    bytes += static_cast<double>(list.capacity() * sizeof(double));
  return bytes;
}

}  // namespace cohesive_lammps
