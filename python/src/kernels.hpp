// python/src/kernels.hpp: `force` and `elastic_force` of a normal law on numbers or on float64
// arrays (through the batch kernels, batch.hpp), shared by the laws' binding sources. A law with
// a history of one scalar takes it as a float (numbers) or as a writable array the caller keeps
// (arrays); history_scalar<History> reads and writes that scalar, specialised next to the laws'
// bindings.
#pragma once

#include <cohesive/batch.hpp>

#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>

#include "common.hpp"

namespace cohesive_python {

template <class Law>
constexpr bool stateless = std::is_empty<typename Law::history_type>::value;

/// The one scalar of a history and back: `static double get(const History&)` and
/// `static History make(double)`, specialised for each history type that is bound.
template <class History>
struct history_scalar;

template <class Law>
double history_value(const typename Law::history_type& h) {
  return history_scalar<typename Law::history_type>::get(h);
}
template <class Law>
typename Law::history_type history_of(double v) {
  return history_scalar<typename Law::history_type>::make(v);
}

/// A parameter as the reprs print it: 17 significant digits, so that it reads back exactly.
inline std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// ---- force and elastic_force on numbers or arrays ------------------------------------------

template <class Law>
py::object force(const Law& law, const std::string& fn, py::handle overlap, py::handle rate,
                 py::handle mass, py::object history, py::object out) {
  if (is_number(overlap) && is_number(rate) && is_number(mass)) {
    if (!out.is_none()) throw py::type_error(fn + ": out is for array inputs only");
    const double d = overlap.cast<double>(), r = rate.cast<double>(), m = mass.cast<double>();
    if constexpr (stateless<Law>) {
      if (!history.is_none()) throw py::type_error(fn + ": this law has no history");
      return py::float_(law.force(d, r, m));
    } else {
      auto h = history_of<Law>(history.is_none() ? 0.0 : history.cast<double>());
      const double n = law.force(d, r, m, h);
      return py::make_tuple(n, history_value<Law>(h));
    }
  }
  if (is_number(overlap) || is_number(rate) || is_number(mass))
    throw py::type_error(fn + ": overlap, overlap_rate and effective_mass must be all numbers "
                              "or all float64 arrays of one length");
  const array_view d = float64_array(overlap, fn, "overlap");
  const array_view r = float64_array(rate, fn, "overlap_rate");
  const array_view m = float64_array(mass, fn, "effective_mass");
  require_same_size(fn, "overlap_rate", r, "overlap", d);
  require_same_size(fn, "effective_mass", m, "overlap", d);
  py::object result = out;
  array_view o;
  if (out.is_none()) {
    result = new_array(d.size);
    o = float64_array(result, fn, "out", true);
  } else {
    o = float64_array(out, fn, "out", true);
    require_same_size(fn, "out", o, "overlap", d);
  }
  if constexpr (stateless<Law>) {
    if (!history.is_none()) throw py::type_error(fn + ": this law has no history");
    py::gil_scoped_release unlocked;
    cohesive::batch_force(law, d.size, d.data, r.data, m.data, o.data);
  } else {
    if (history.is_none())
      throw py::type_error(fn + ": history is required with arrays: a writable float64 array, "
                                "one value per contact, kept by the caller (zeros: fresh contacts)");
    const array_view h = float64_array(history, fn, "history", true);
    require_same_size(fn, "history", h, "overlap", d);
    py::gil_scoped_release unlocked;
    cohesive::batch_force(law, d.size, d.data, r.data, m.data, h.data, o.data);
  }
  return result;
}

template <class Law>
py::object elastic_force(const Law& law, const std::string& fn, py::handle overlap,
                         py::object history) {
  if constexpr (stateless<Law>) {
    if (!history.is_none()) throw py::type_error(fn + ": this law has no history");
  }
  if (is_number(overlap)) {
    typename Law::history_type h{};
    if constexpr (!stateless<Law>) {
      if (!history.is_none()) h = history_of<Law>(history.cast<double>());
    }
    return py::float_(law.elastic_force(overlap.cast<double>(), h));
  }
  const array_view d = float64_array(overlap, fn, "overlap");
  array_view h;
  if constexpr (!stateless<Law>) {
    if (!history.is_none()) {
      h = float64_array(history, fn, "history");
      require_same_size(fn, "history", h, "overlap", d);
    }
  }
  auto result = new_array(d.size);
  double* o = result.mutable_data();
  for (std::size_t i = 0; i < d.size; ++i) {
    typename Law::history_type hi{};
    if constexpr (!stateless<Law>) {
      if (h.data) hi = history_of<Law>(h.data[i]);
    }
    o[i] = law.elastic_force(d.data[i], hi);
  }
  return std::move(result);
}

template <class Law, class Class>
void def_kernels(Class& c, const char* name, const char* history_doc,
                 const char* where_zero = "0 where overlap <= 0.") {
  const std::string fn_force = std::string(name) + ".force";
  const std::string fn_elastic = std::string(name) + ".elastic_force";
  const std::string force_doc =
      std::string(
          "force(overlap, overlap_rate, effective_mass, history=None, out=None)\n\n"
          "Normal force N [N] (> 0 repulsive, < 0 adhesive); ") +
      where_zero +
      std::string(
          "\n\n"
          "overlap        delta [m], > 0 in contact\n"
          "overlap_rate   d(delta)/dt [m/s], > 0 while the pair approaches\n"
          "effective_mass m_eff = m_i m_j/(m_i + m_j) [kg] (m/2 for two identical particles)\n\n"
          "Numbers give a number. Float64 arrays of one length (one-dimensional, C-contiguous; "
          "no implicit casts) give an array, through the SIMD batch kernel; `out`, a writable "
          "float64 array of the same length, receives the result without an allocation.\n") +
      history_doc;
  c.def(
      "force",
      [fn_force](const Law& law, py::handle overlap, py::handle rate, py::handle mass,
                 py::object history, py::object out) {
        return force(law, fn_force, overlap, rate, mass, std::move(history), std::move(out));
      },
      py::arg("overlap"), py::arg("overlap_rate"), py::arg("effective_mass"),
      py::arg("history") = py::none(), py::arg("out") = py::none(), force_doc.c_str());
  c.def(
      "elastic_force",
      [fn_elastic](const Law& law, py::handle overlap, py::object history) {
        return elastic_force(law, fn_elastic, overlap, std::move(history));
      },
      py::arg("overlap"), py::arg("history") = py::none(),
      "elastic_force(overlap, history=None)\n\n"
      "The elastic part N_el(delta) [N] (no damping), on a number or a float64 array; the "
      "history (if the law has one) is read, not changed.");
}

}  // namespace cohesive_python
