#include <pbx/base/lanes.h>
#include <pbx/base/lanes_exp.h>
#include <pbx/material/viscoelastic.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace pbx
{
  namespace Material
  {
    namespace
    {
      const std::string law_name = "viscoelastic";

      // doc/viscoelastic.md: Estane, 22 Prony terms at T0 = 292 K.
      const char *default_moduli =
        "4.1687e3, 7.4131e3, 1.5849e4, 3.8019e4, 6.7608e4, 8.9125e4, "
        "1.1561e5, 1.4223e5, 1.6218e5, 2.2182e5, 4.7534e5, 2.6182e6, "
        "1.2882e7, 5.2481e7, 2.2387e8, 4.3652e8, 4.5709e8, 3.4674e8, "
        "2.5119e8, 1.7783e8, 1.1749e8, 7.5858e7";

      std::string
      default_times()
      {
        // tau_i = 1.5 10^(8 - i) s, i = 1..22.
        std::string result;
        for (int i = 1; i <= 22; ++i)
          result +=
            (i > 1 ? ", " : "") + std::string("1.5e") + std::to_string(8 - i);
        return result;
      }

      std::string
      to_string(const double x)
      {
        std::ostringstream s;
        s << x;
        return s.str();
      }

      std::vector<double>
      parse_list(const std::string &text, const std::string &entry)
      {
        std::vector<double> result;
        for (const std::string &item :
             dealii::Utilities::split_string_list(text, ','))
          {
            try
              {
                result.push_back(dealii::Utilities::string_to_double(item));
              }
            catch (...)
              {
                AssertThrow(false,
                            dealii::ExcMessage("Bulk law " + law_name +
                                               ", entry '" + entry + "': <" +
                                               item + "> is not a number."));
              }
          }
        return result;
      }

      /** Lane @p l of a value: the value itself for one cell. */
      inline double
      lane(const double v, const unsigned int)
      {
        return v;
      }

      inline double
      lane(const Lanes &v, const unsigned int l)
      {
        return v[l];
      }

      /** The history of one cell of a block: its values, @p lanes apart
       * (the layout of BulkLaw::history_index() within a block). */
      struct LaneValues
      {
        double *h;

        double
        get(const unsigned int j) const
        {
          return h[j * Viscoelastic::lanes];
        }

        void
        set(const unsigned int j, const double v) const
        {
          h[j * Viscoelastic::lanes] = v;
        }

        void
        prefetch(const unsigned int) const
        {}
      };

      /** The history of all cells of a block, each value one vector. */
      struct BlockValues
      {
        double *h;

        Lanes
        get(const unsigned int j) const
        {
          return load_lanes(h + j * Viscoelastic::lanes);
        }

        void
        set(const unsigned int j, const Lanes &v) const
        {
          store_lanes(h + j * Viscoelastic::lanes, v);
        }

        /** The next block's history (null for the last), whose value j
         * prefetch() asks the caches for while this block is integrated. */
        const double *next;

        void
        prefetch(const unsigned int j) const
        {
          if (next != nullptr)
            __builtin_prefetch(next + j * Viscoelastic::lanes, 1);
        }
      };

      /** |s|^2 = s:s of a deviator stored as (m, d, q). */
      template <typename V>
      inline V
      norm_square(const V &m, const V &d, const V &q)
      {
        return 6. * m * m + 2. * (d * d + q * q);
      }

      /** P = tau F^{-T}, in-plane, tau = (xx, yy, xy). */
      template <typename V>
      inline void
      first_piola(const V *F, const V &txx, const V &tyy, const V &txy, V *P)
      {
        const V inv_J = 1. / (F[0] * F[3] - F[1] * F[2]);
        P[0]          = (txx * F[3] - txy * F[1]) * inv_J;
        P[1]          = (txy * F[0] - txx * F[2]) * inv_J;
        P[2]          = (txy * F[3] - tyy * F[1]) * inv_J;
        P[3]          = (tyy * F[0] - txy * F[2]) * inv_J;
      }
    } // namespace



    Viscoelastic::Parameters
    Viscoelastic::default_parameters()
    {
      Parameters p;
      p.moduli           = parse_list(default_moduli, "Prony moduli");
      p.relaxation_times = parse_list(default_times(), "Relaxation times");
      return p;
    }



    Viscoelastic::Viscoelastic(const Parameters &parameters)
      : parameters(parameters)
    {
      check_and_prepare();
    }



    Viscoelastic::Viscoelastic(dealii::ParameterHandler &prm)
    {
      parameters.moduli = parse_list(prm.get("Prony moduli"), "Prony moduli");
      parameters.relaxation_times =
        parse_list(prm.get("Relaxation times"), "Relaxation times");
      parameters.long_term_modulus = prm.get_double("Long-term shear modulus");
      parameters.bulk_modulus      = prm.get_double("Bulk modulus");
      parameters.C1                = prm.get_double("WLF C1");
      parameters.C2                = prm.get_double("WLF C2");
      parameters.reference_temperature =
        prm.get_double("WLF reference temperature");
      parameters.fold = prm.get_bool("Fold fast branches");
      check_and_prepare();
    }



    void
    Viscoelastic::declare_parameters(dealii::ParameterHandler &prm,
                                     const std::string        &phase)
    {
      // The same defaults serve either phase: the law is the binder's.
      (void)phase;
      prm.declare_entry(
        "Prony moduli",
        default_moduli,
        dealii::Patterns::List(dealii::Patterns::Double(), 1, max_n_branches),
        "Shear moduli G_i of the Prony branches, comma separated, each "
        "positive; as many as 'Relaxation times'. Units: Pa.");
      prm.declare_entry(
        "Relaxation times",
        default_times(),
        dealii::Patterns::List(dealii::Patterns::Double(), 1, max_n_branches),
        "Relaxation times tau_i of the Prony branches at the WLF reference "
        "temperature, comma separated, each positive; as many as 'Prony "
        "moduli'. Units: s.");
      prm.declare_entry("Long-term shear modulus",
                        "0",
                        dealii::Patterns::Double(),
                        "Fully relaxed shear modulus G_inf (zero or "
                        "positive). Units: Pa.");
      prm.declare_entry("Bulk modulus",
                        "3.65e9",
                        dealii::Patterns::Double(),
                        "Bulk modulus K of the hydrostatic part (positive). "
                        "Units: Pa.");
      prm.declare_entry("WLF C1",
                        "6.5",
                        dealii::Patterns::Double(),
                        "WLF constant C1 in log10 A_T = -C1 (T - T0)/(C2 + "
                        "T - T0) (positive). Units: dimensionless.");
      prm.declare_entry("WLF C2",
                        "120",
                        dealii::Patterns::Double(),
                        "WLF constant C2 (positive); temperatures at or "
                        "below T0 - C2 + 10 K are refused. Units: K.");
      prm.declare_entry("WLF reference temperature",
                        "292",
                        dealii::Patterns::Double(),
                        "WLF reference temperature T0 at which the "
                        "relaxation times are given (positive). Units: K.");
      prm.declare_entry(
        "Fold fast branches",
        "true",
        dealii::Patterns::Bool(),
        "Evaluate branches whose shifted relaxation time is below 1/40 of "
        "the time step together, in closed form (exact to round-off). "
        "Units: none (true/false).");
    }



    void
    Viscoelastic::check_and_prepare()
    {
      const std::string where = "Bulk law " + law_name + ", entry ";
      const auto       &G     = parameters.moduli;
      const auto       &tau   = parameters.relaxation_times;
      AssertThrow(G.size() == tau.size(),
                  dealii::ExcMessage(
                    where + "'Prony moduli' has " + std::to_string(G.size()) +
                    " values but 'Relaxation times' has " +
                    std::to_string(tau.size()) +
                    "; the two lists must have equal lengths."));
      AssertThrow(!G.empty() && G.size() <= max_n_branches,
                  dealii::ExcMessage(
                    where + "'Prony moduli': need between 1 and " +
                    std::to_string(max_n_branches) + " branches."));
      for (unsigned int i = 0; i < G.size(); ++i)
        {
          AssertThrow(G[i] > 0 && std::isfinite(G[i]),
                      dealii::ExcMessage(where + "'Prony moduli': value " +
                                         std::to_string(i + 1) + " (" +
                                         to_string(G[i]) +
                                         ") is not a positive modulus (Pa)."));
          AssertThrow(tau[i] > 0 && std::isfinite(tau[i]),
                      dealii::ExcMessage(where + "'Relaxation times': value " +
                                         std::to_string(i + 1) + " (" +
                                         to_string(tau[i]) +
                                         ") is not a positive time (s)."));
        }
      AssertThrow(parameters.long_term_modulus >= 0 &&
                    std::isfinite(parameters.long_term_modulus),
                  dealii::ExcMessage(where + "'Long-term shear modulus' (" +
                                     to_string(parameters.long_term_modulus) +
                                     ") must be zero or positive (Pa)."));
      AssertThrow(parameters.bulk_modulus > 0 &&
                    std::isfinite(parameters.bulk_modulus),
                  dealii::ExcMessage(where + "'Bulk modulus' (" +
                                     to_string(parameters.bulk_modulus) +
                                     ") must be positive (Pa)."));
      AssertThrow(parameters.C1 > 0 && std::isfinite(parameters.C1),
                  dealii::ExcMessage(where + "'WLF C1' (" +
                                     to_string(parameters.C1) +
                                     ") must be positive."));
      AssertThrow(parameters.C2 > 0 && std::isfinite(parameters.C2),
                  dealii::ExcMessage(where + "'WLF C2' (" +
                                     to_string(parameters.C2) +
                                     ") must be positive (K)."));
      AssertThrow(parameters.reference_temperature > 0 &&
                    std::isfinite(parameters.reference_temperature),
                  dealii::ExcMessage(
                    where + "'WLF reference temperature' (" +
                    to_string(parameters.reference_temperature) +
                    ") must be positive (K)."));

      // Sort the branches by decreasing relaxation time: the branches a
      // step folds are then always the last ones.
      n_branches = G.size();
      std::vector<unsigned int> order(n_branches);
      std::iota(order.begin(), order.end(), 0u);
      std::stable_sort(order.begin(),
                       order.end(),
                       [&](const unsigned int a, const unsigned int b) {
                         return tau[a] > tau[b];
                       });
      std::vector<double> sorted_G(n_branches), sorted_tau(n_branches);
      for (unsigned int i = 0; i < n_branches; ++i)
        {
          sorted_G[i]   = G[order[i]];
          sorted_tau[i] = tau[order[i]];
        }
      parameters.moduli           = sorted_G;
      parameters.relaxation_times = sorted_tau;

      instantaneous_shear_modulus =
        std::accumulate(sorted_G.begin(),
                        sorted_G.end(),
                        parameters.long_term_modulus);

      inverse_times.resize(n_branches);
      two_moduli.resize(n_branches);
      inverse_four_moduli.resize(n_branches);
      fold_viscosity.assign(n_branches + 1, 0.);
      fold_energy.assign(n_branches + 1, 0.);
      for (unsigned int i = 0; i < n_branches; ++i)
        {
          inverse_times[i]       = 1. / sorted_tau[i];
          two_moduli[i]          = 2. * sorted_G[i];
          inverse_four_moduli[i] = 0.25 / sorted_G[i];
        }
      for (unsigned int i = n_branches; i-- > 0;)
        {
          fold_viscosity[i] =
            fold_viscosity[i + 1] + sorted_G[i] * sorted_tau[i];
          fold_energy[i] =
            fold_energy[i + 1] + sorted_G[i] * sorted_tau[i] * sorted_tau[i];
        }
    }



    std::string
    Viscoelastic::name() const
    {
      return law_name;
    }



    double
    Viscoelastic::dilatational_modulus() const
    {
      return parameters.bulk_modulus + 4. / 3. * instantaneous_shear_modulus;
    }



    double
    Viscoelastic::youngs_modulus() const
    {
      const double K = parameters.bulk_modulus;
      const double G = instantaneous_shear_modulus;
      return 9. * K * G / (3. * K + G);
    }



    double
    Viscoelastic::shear_modulus() const
    {
      return instantaneous_shear_modulus;
    }



    unsigned int
    Viscoelastic::n_history_values() const
    {
      return branch_index + values_per_branch * n_branches;
    }



    void
    Viscoelastic::initialize_history(double           *history,
                                     const std::size_t n_cells) const
    {
      std::fill(history, history + history_size(n_cells), 0.);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      // every cell of the whole blocks, the ones that round the last up too
      for (std::size_t c = 0; c < history_size(n_cells) / n_history_values();
           ++c)
        {
          history[history_index(c, n_active_index)]                = n_branches;
          history[history_index(c, coefficient_temperature_index)] = nan;
          history[history_index(c, coefficient_step_index)]        = nan;
        }
    }



    const Viscoelastic::Parameters &
    Viscoelastic::get_parameters() const
    {
      return parameters;
    }



    double
    Viscoelastic::lowest_temperature() const
    {
      return parameters.reference_temperature - parameters.C2 + 10.;
    }



    double
    Viscoelastic::shift_factor(const double temperature) const
    {
      if (!(temperature > lowest_temperature()))
        {
          AssertThrow(false,
                      dealii::ExcMessage(
                        "Bulk law " + law_name + ": temperature " +
                        to_string(temperature) +
                        " K is at or below the WLF limit T0 - C2 + 10 K = " +
                        to_string(lowest_temperature()) + " K (T0 = " +
                        to_string(parameters.reference_temperature) +
                        " K, C2 = " + to_string(parameters.C2) +
                        " K; the shift factor is singular at T0 - C2)."));
        }
      return std::exp(
        -minus_log_shift(temperature - parameters.reference_temperature));
    }



    double
    Viscoelastic::relaxation_modulus(const double time,
                                     const double temperature) const
    {
      const double A = shift_factor(temperature);
      double       G = parameters.long_term_modulus;
      for (unsigned int i = 0; i < n_branches; ++i)
        G += parameters.moduli[i] * std::exp(-time * inverse_times[i] / A);
      return G;
    }



    void
    Viscoelastic::kirchhoff_stress(const double     *history,
                                   const std::size_t c,
                                   double           *tau) const
    {
      const auto H = [&](const unsigned int j) {
        return history[history_index(c, j)];
      };
      const unsigned int k =
        std::min(n_branches, static_cast<unsigned int>(H(n_active_index)));
      double m = H(long_term_index), d = H(long_term_index + 1),
             q          = H(long_term_index + 2);
      const double fold = 2. * fold_viscosity[k];
      m += fold * H(rate_index);
      d += fold * H(rate_index + 1);
      q += fold * H(rate_index + 2);
      for (unsigned int i = 0; i < k; ++i)
        {
          m += H(branch_offset(0) + i);
          d += H(branch_offset(1) + i);
          q += H(branch_offset(2) + i);
        }
      tau[0] = H(hydrostatic_index) + m + d;
      tau[1] = H(hydrostatic_index) + m - d;
      tau[2] = q;
      tau[3] = H(hydrostatic_index) - 2. * m;
    }



    double
    Viscoelastic::stored_energy(const double     *history,
                                const std::size_t c) const
    {
      const auto H = [&](const unsigned int j) {
        return history[history_index(c, j)];
      };
      const unsigned int k   = static_cast<unsigned int>(H(n_active_index));
      double             psi = H(hydrostatic_index) * H(hydrostatic_index) /
                   (2. * parameters.bulk_modulus);
      if (parameters.long_term_modulus > 0)
        psi += norm_square(H(long_term_index),
                           H(long_term_index + 1),
                           H(long_term_index + 2)) /
               (4. * parameters.long_term_modulus);
      psi += fold_energy[k] *
             norm_square(H(rate_index), H(rate_index + 1), H(rate_index + 2));
      for (unsigned int i = 0; i < k; ++i)
        psi += norm_square(H(branch_offset(0) + i),
                           H(branch_offset(1) + i),
                           H(branch_offset(2) + i)) *
               inverse_four_moduli[i];
      return psi;
    }



    double
    Viscoelastic::accumulated_dissipation(const double     *history,
                                          const std::size_t c) const
    {
      return history[history_index(c, dissipation_index)];
    }



    void
    Viscoelastic::compute_step_coefficients(const double  time_step,
                                            const double *temperature,
                                            double       *h) const
    {
      // Per lane: the reduced step dt / A_T, and the number of branches
      // integrated one by one. x_i = reduced step / tau_i grows with i
      // (branches by decreasing tau_i, so that 1/tau_i and its products
      // grow too), so the folded branches (x > 40) are the last: the
      // branches with x <= 40 are counted. In lanes, A_T = 10^(-C1 dT / (C2
      // + dT)) by exp_negative(); outside its range (extreme WLF constants)
      // one by one.
      const double *const inv_times = inverse_times.data();
      for (unsigned int l = 0; l < lanes; ++l)
        if (!(temperature[l] > lowest_temperature()))
          shift_factor(temperature[l]); // throws, with the reason
      const Lanes zero = Lanes{}, one = zero + 1.;
      const Lanes dT =
        load_lanes(temperature) - parameters.reference_temperature;
      const Lanes exponent = minus_log_shift(dT);
      bool        in_range = true;
      for (unsigned int l = 0; l < lanes; ++l)
        in_range = in_range && std::abs(exponent[l]) <= 700.;
      Lanes reduced;
      if (in_range)
        reduced = time_step / exp_negative(exponent);
      else
        for (unsigned int l = 0; l < lanes; ++l)
          reduced[l] = time_step / shift_factor(temperature[l]);
      Lanes active_branches = zero + double(n_branches);
      if (parameters.fold)
        {
          active_branches = zero;
          for (unsigned int i = 0; i < n_branches; ++i)
            active_branches +=
              reduced * inv_times[i] > fold_threshold ? zero : one;
        }
      double       reduced_step[lanes];
      unsigned int n_active[lanes];
      unsigned int most_active = 0;
      store_lanes(reduced_step, reduced);
      for (unsigned int l = 0; l < lanes; ++l)
        {
          n_active[l] = static_cast<unsigned int>(active_branches[l]);
          most_active = std::max(most_active, n_active[l]);
        }
      // gamma = exp(-x), 1 - alpha = (1 - gamma)/x, without cancellation
      // for small x, all in SIMD lanes (lanes_exp.h). Below x = 1e-4 (the
      // slow branches) four Taylor terms are exact to round-off (remainder
      // below x^4/24 < 5e-18) and cost no exponential; up to x = 0.5 the
      // series of (1 - gamma)/x; above it e^{-x}, and (1 - gamma)/x by a
      // division. A folded branch's entries are not used: they keep the
      // Taylor terms at x capped to 1, so that they stay finite. Each
      // branch computes only the forms some lane needs: x_i of the lanes
      // lies between the products of the smallest and the largest reduced
      // step with 1/tau_i (rounding is monotonic).
      double *const       gamma     = h + branch_offset(3) * lanes;
      double *const       stiffness = h + branch_offset(4) * lanes;
      const double *const two_G     = two_moduli.data();
      const Lanes         half = zero + 0.5, slowest = zero + 1e-4;
      const Lanes         longest = zero + 700.;
      const double        least_step =
        *std::min_element(reduced_step, reduced_step + lanes);
      const double largest_step =
        *std::max_element(reduced_step, reduced_step + lanes);
      for (unsigned int i = 0; i < most_active; ++i)
        {
          const Lanes exact = reduced * inv_times[i];
          const Lanes x     = exact < one ? exact : one;
          Lanes       g     = 1. - x * (1. - x * (0.5 - x * (1. / 6.)));
          Lanes       k =
            two_G[i] * (1. - x * (0.5 - x * (1. / 6. - x * (1. / 24.))));
          const double least = least_step * inv_times[i];
          const double most  = largest_step * inv_times[i];
          if (most >= 1e-4)
            {
              const auto taylor =
                (exact < slowest) | (active_branches <= double(i));
              if (least < 0.5)
                {
                  const Lanes s =
                    one_minus_exp_over_x(exact < half ? exact : half);
                  const auto series = exact < half;
                  g                 = taylor | !series ? g : 1. - exact * s;
                  k                 = taylor | !series ? k : two_G[i] * s;
                }
              if (most >= 0.5)
                {
                  const Lanes e =
                    exp_negative(exact < longest ? exact : longest);
                  const auto beyond = exact > longest;
                  const auto full   = !(taylor | (exact < half));
                  g                 = full ? (beyond ? zero : e) : g;
                  k                 = full ? two_G[i] * (1. - g) / exact : k;
                }
            }
          store_lanes(gamma + i * lanes, g);
          store_lanes(stiffness + i * lanes, k);
        }
      for (unsigned int l = 0; l < lanes; ++l)
        {
          h[coefficient_temperature_index * lanes + l] = temperature[l];
          h[coefficient_step_index * lanes + l]        = time_step;
          // (a binder frozen by the WLF shift, A_T beyond the doubles, has
          // a reduced step of 0 and no folded branch to take a rate from)
          h[inverse_reduced_step_index * lanes + l] =
            reduced_step[l] > 0 ? 1. / reduced_step[l] : 0.;
          h[coefficient_n_active_index * lanes + l] = n_active[l];
        }
    }



    void
    Viscoelastic::update(const double time_step, const CellBatch &batch) const
    {
      AssertThrow(time_step > 0,
                  dealii::ExcMessage("Bulk law " + law_name +
                                     ": the time step must be positive."));
      const unsigned int n_values = n_history_values();
      // The lanes that round the last block up are cells at rest at the
      // first cell's temperature; what they compute is not handed out.
      const double identity[4] = {1., 0., 0., 1.};
      for (std::size_t c0 = 0; c0 < batch.n_cells; c0 += lanes)
        {
          const unsigned int n_cells = static_cast<unsigned int>(
            std::min<std::size_t>(lanes, batch.n_cells - c0));
          double *const h = batch.history + c0 * n_values;
          const double *F[lanes], *F_old[lanes];
          double        T[lanes];
          for (unsigned int l = 0; l < lanes; ++l)
            {
              const bool real = l < n_cells;
              F[l]            = real ? batch.F + 4 * (c0 + l) : identity;
              F_old[l]        = real ? batch.F_old + 4 * (c0 + l) : identity;
              T[l]            = batch.temperature[c0 + (real ? l : 0)];
            }

          // Step coefficients of the block, recomputed only when the
          // temperature of one of its cells or the step changed (a NaN key
          // never matches).
          bool same = true;
          for (unsigned int l = 0; l < lanes; ++l)
            same = same &&
                   T[l] == h[coefficient_temperature_index * lanes + l] &&
                   time_step == h[coefficient_step_index * lanes + l];
          // (a whole block's temperatures from the batch: T, just written
          // lane by lane, would be read back as one vector only once the
          // writes are done)
          if (!same)
            compute_step_coefficients(time_step,
                                      n_cells == lanes ?
                                        batch.temperature + c0 :
                                        T,
                                      h);

          // Every lane with the same branches integrated now and in the
          // last step: all lanes side by side; otherwise one by one.
          double       P[lanes][4], stored[lanes], dissipated[lanes];
          const double n_active = h[coefficient_n_active_index * lanes];
          bool         uniform  = true;
          for (unsigned int l = 0; l < lanes; ++l)
            uniform = uniform &&
                      h[coefficient_n_active_index * lanes + l] == n_active &&
                      h[n_active_index * lanes + l] == n_active;
          // A whole block reads its F and writes its P as columns of the
          // contiguous rows of its cells.
          const bool full = n_cells == lanes;
          if (uniform)
            {
              Lanes F_lanes[4], F_old_lanes[4], P_lanes[4], psi, d;
              if (full)
                {
                  load_columns(batch.F + 4 * c0, F_lanes);
                  load_columns(batch.F_old + 4 * c0, F_old_lanes);
                }
              else
                for (unsigned int k = 0; k < 4; ++k)
                  for (unsigned int l = 0; l < lanes; ++l)
                    {
                      F_lanes[k][l]     = F[l][k];
                      F_old_lanes[k][l] = F_old[l][k];
                    }
              const unsigned int n = static_cast<unsigned int>(n_active);
              integrate(F_lanes,
                        F_old_lanes,
                        BlockValues{h,
                                    c0 + lanes < batch.n_cells ?
                                      h + lanes * n_values :
                                      nullptr},
                        n,
                        n,
                        P_lanes,
                        psi,
                        d);
              if (full)
                {
                  // written here, not by the copies below
                  store_columns(P_lanes, batch.P + 4 * c0);
                  if (batch.stored_energy != nullptr)
                    store_lanes(batch.stored_energy + c0, psi);
                  if (batch.dissipation != nullptr)
                    store_lanes(batch.dissipation + c0, d);
                  continue;
                }
              for (unsigned int l = 0; l < lanes; ++l)
                {
                  for (unsigned int k = 0; k < 4; ++k)
                    P[l][k] = P_lanes[k][l];
                  stored[l]     = psi[l];
                  dissipated[l] = d[l];
                }
            }
          else
            for (unsigned int l = 0; l < lanes; ++l)
              {
                const LaneValues values{h + l};
                integrate(F[l],
                          F_old[l],
                          values,
                          std::min(n_branches,
                                   static_cast<unsigned int>(
                                     values.get(n_active_index))),
                          static_cast<unsigned int>(
                            values.get(coefficient_n_active_index)),
                          P[l],
                          stored[l],
                          dissipated[l]);
              }

          for (unsigned int l = 0; l < n_cells; ++l)
            {
              std::copy(P[l], P[l] + 4, batch.P + 4 * (c0 + l));
              if (batch.stored_energy != nullptr)
                batch.stored_energy[c0 + l] = stored[l];
              if (batch.dissipation != nullptr)
                batch.dissipation[c0 + l] = dissipated[l];
            }
        }
    }



    template <typename V, typename Values>
    void
    Viscoelastic::integrate(const V           *F,
                            const V           *F0,
                            const Values      &h,
                            const unsigned int k_old,
                            const unsigned int n_active,
                            V                 *P,
                            V                 &stored_energy,
                            V                 &dissipation) const
    {
      const double        K              = parameters.bulk_modulus;
      const double        G_inf          = parameters.long_term_modulus;
      const double        two_G_inf      = 2. * G_inf;
      const double        inv_four_G_inf = G_inf > 0 ? 0.25 / G_inf : 0.;
      const double        inv_two_K      = 0.5 / K;
      const double *const times          = parameters.relaxation_times.data();
      const V inverse_reduced_step       = h.get(inverse_reduced_step_index);
      for (unsigned int j = 0; j < branch_index; ++j)
        h.prefetch(j);

      // Kinematics: L dt = (F - F0) Fm^{-1}, Fm = (F + F0)/2.
      const V Fm0 = 0.5 * (F[0] + F0[0]), Fm1 = 0.5 * (F[1] + F0[1]),
              Fm2 = 0.5 * (F[2] + F0[2]), Fm3 = 0.5 * (F[3] + F0[3]);
      const V Jm = Fm0 * Fm3 - Fm1 * Fm2;
      const V J  = F[0] * F[3] - F[1] * F[2];
      for (unsigned int l = 0; l < sizeof(V) / sizeof(double); ++l)
        if (!(lane(Jm, l) > 0 && lane(J, l) > 0))
          {
            AssertThrow(false,
                        dealii::ExcMessage(
                          "Bulk law " + law_name +
                          ": a binder cell is inverted (det F = " +
                          to_string(lane(J, l)) + ")."));
          }
      const V inv_Jm = 1. / Jm;
      const V dF0 = F[0] - F0[0], dF1 = F[1] - F0[1], dF2 = F[2] - F0[2],
              dF3 = F[3] - F0[3];
      const V L0  = (dF0 * Fm3 - dF1 * Fm2) * inv_Jm;
      const V L1  = (dF1 * Fm0 - dF0 * Fm1) * inv_Jm;
      const V L2  = (dF2 * Fm3 - dF3 * Fm2) * inv_Jm;
      const V L3  = (dF3 * Fm0 - dF2 * Fm1) * inv_Jm;

      // D dt and its deviator as (m, d, q); the trace.
      const V trace = L0 + L3;
      const V em    = trace * (1. / 6.);
      const V ed    = 0.5 * (L0 - L3);
      const V eq    = 0.5 * (L1 + L2);

      // Hughes-Winget rotation Q = (I - W dt/2)^{-1}(I + W dt/2): a rotation
      // by phi with tan(phi/2) = W_xy dt/2; a symmetric tensor's (d, q) turn
      // by 2 phi.
      const V half_w  = 0.25 * (L1 - L2);
      const V inv_n   = 1. / (1. + half_w * half_w);
      const V cos_phi = (1. - half_w * half_w) * inv_n;
      const V sin_phi = 2. * half_w * inv_n;
      const V C       = cos_phi * cos_phi - sin_phi * sin_phi;
      const V S       = 2. * cos_phi * sin_phi;

      // Old and new state; psi_old and psi collect the deviatoric stored
      // energy.
      const V tau_H_old = h.get(hydrostatic_index);
      const V tau_H     = tau_H_old + K * trace;
      V       psi_old{};
      V       psi{};

      V m_old{}, d_old{}, q_old{};
      V m{}, d{}, q{};
      if (G_inf > 0)
        {
          m_old = h.get(long_term_index);
          d_old = h.get(long_term_index + 1);
          q_old = h.get(long_term_index + 2);
          psi_old += norm_square(m_old, d_old, q_old) * inv_four_G_inf;
          m = m_old + two_G_inf * em;
          d = C * d_old + S * q_old + two_G_inf * ed;
          q = C * q_old - S * d_old + two_G_inf * eq;
          h.set(long_term_index, m);
          h.set(long_term_index + 1, d);
          h.set(long_term_index + 2, q);
          psi += norm_square(m, d, q) * inv_four_G_inf;
        }

      // Folded branches of the last step.
      const V rm_old = h.get(rate_index), rd_old = h.get(rate_index + 1),
              rq_old = h.get(rate_index + 2);
      {
        const double f = 2. * fold_viscosity[k_old];
        m_old += f * rm_old;
        d_old += f * rd_old;
        q_old += f * rq_old;
        psi_old += fold_energy[k_old] * norm_square(rm_old, rd_old, rq_old);
      }

      // Branches integrated one by one, the sums in branch order.
      const unsigned int hm = branch_offset(0), hd = branch_offset(1),
                         hq = branch_offset(2), hg = branch_offset(3),
                         hb = branch_offset(4);
      for (unsigned int i = 0; i < n_active; ++i)
        {
          V sm, sd, sq;
          if (i < k_old)
            {
              sm = h.get(hm + i);
              sd = h.get(hd + i);
              sq = h.get(hq + i);
              m_old += sm;
              d_old += sd;
              q_old += sq;
              psi_old += norm_square(sm, sd, sq) * inverse_four_moduli[i];
            }
          else
            {
              // Folded in the last step: its exact stress.
              const double f = two_moduli[i] * times[i];
              sm             = f * rm_old;
              sd             = f * rd_old;
              sq             = f * rq_old;
            }
          h.prefetch(hm + i);
          h.prefetch(hd + i);
          h.prefetch(hq + i);
          h.prefetch(hg + i);
          h.prefetch(hb + i);
          const V g = h.get(hg + i), b = h.get(hb + i);
          sm        = g * sm + b * em;
          const V r = C * sd + S * sq;
          sq        = g * (C * sq - S * sd) + b * eq;
          sd        = g * r + b * ed;
          h.set(hm + i, sm);
          h.set(hd + i, sd);
          h.set(hq + i, sq);
          m += sm;
          d += sd;
          q += sq;
          psi += norm_square(sm, sd, sq) * inverse_four_moduli[i];
        }
      // Branches stored one by one in the last step, folded now.
      for (unsigned int i = n_active; i < k_old; ++i)
        {
          const V sm = h.get(hm + i), sd = h.get(hd + i), sq = h.get(hq + i);
          m_old += sm;
          d_old += sd;
          q_old += sq;
          psi_old += norm_square(sm, sd, sq) * inverse_four_moduli[i];
        }

      // Folded branches of this step: s_i = 2 G_i tau_i dev(D dt)/dxi.
      {
        const V rm = em * inverse_reduced_step, rd = ed * inverse_reduced_step,
                rq     = eq * inverse_reduced_step;
        const double f = 2. * fold_viscosity[n_active];
        m += f * rm;
        d += f * rd;
        q += f * rq;
        psi += fold_energy[n_active] * norm_square(rm, rd, rq);
        h.set(rate_index, rm);
        h.set(rate_index + 1, rd);
        h.set(rate_index + 2, rq);
        h.set(n_active_index, V{} + double(n_active));
      }
      h.set(hydrostatic_index, tau_H);

      // Work of the step, tau_mid : D dt with tau_mid the mean of the
      // rotated old and the new stress. Its hydrostatic part equals the
      // change of (tau^H)^2/(2K) exactly and is left out of both.
      const V m_rot = m_old;
      const V d_rot = C * d_old + S * q_old;
      const V q_rot = C * q_old - S * d_old;
      const V work =
        3. * (m_rot + m) * em + (d_rot + d) * ed + (q_rot + q) * eq;
      const V psi_deviatoric = psi;
      psi += tau_H * tau_H * inv_two_K;
      first_piola(F, tau_H + m + d, tau_H + m - d, q, P);
      dissipation = work - (psi_deviatoric - psi_old);
      h.set(dissipation_index, h.get(dissipation_index) + dissipation);
      stored_energy = psi;
    }



    PBX_REGISTER_BULK_LAW(
      Viscoelastic,
      "viscoelastic",
      "finite-strain generalized Maxwell law with a Prony series and the WLF "
      "shift (the binder)")
  } // namespace Material
} // namespace pbx
