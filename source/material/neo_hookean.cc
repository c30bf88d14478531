#include <pbx/material/neo_hookean.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <sstream>

namespace pbx
{
  namespace Material
  {
    NeoHookean::NeoHookean(const double bulk_modulus,
                           const double shear_modulus)
      : lambda(bulk_modulus - 2. / 3. * shear_modulus)
      , mu(shear_modulus)
    {
      AssertThrow(
        bulk_modulus > 0 && shear_modulus > 0,
        dealii::ExcMessage(
          "neo-hookean: Bulk modulus and Shear modulus must be > 0."));
    }

    NeoHookean::NeoHookean(dealii::ParameterHandler &prm)
      : NeoHookean(prm.get_double("Bulk modulus"),
                   prm.get_double("Shear modulus"))
    {}

    void
    NeoHookean::declare_parameters(dealii::ParameterHandler &prm,
                                   const std::string        &phase)
    {
      // Binder: the instantaneous moduli of the Prony series
      // (doc/viscoelastic.md); grain: HMX, E = 25.325 GPa, nu = 0.25.
      const bool binder = (phase == "Binder");
      prm.declare_entry("Bulk modulus",
                        binder ? "3.65e9" : "16.883e9",
                        dealii::Patterns::Double(0),
                        "Bulk modulus K (small-strain). Units: Pa.");
      prm.declare_entry("Shear modulus",
                        binder ? "2.156e9" : "10.13e9",
                        dealii::Patterns::Double(0),
                        "Shear modulus mu (small-strain). Units: Pa.");
    }

    std::string
    NeoHookean::name() const
    {
      return "neo-hookean";
    }

    double
    NeoHookean::dilatational_modulus() const
    {
      return lambda + 2 * mu;
    }

    double
    NeoHookean::youngs_modulus() const
    {
      const double K = lambda + 2. / 3. * mu;
      return 9 * K * mu / (3 * K + mu);
    }

    double
    NeoHookean::shear_modulus() const
    {
      return mu;
    }

    void
    NeoHookean::stress(const double *F, double *P, double &energy) const
    {
      const double J = F[0] * F[3] - F[1] * F[2];
      AssertThrow(J > 0,
                  dealii::ExcMessage(
                    "neo-hookean: an element has inverted (J = " +
                    std::to_string(J) +
                    "); the time step is too large or the mesh too coarse "
                    "for this loading."));
      const double logJ = std::log(J), inv_J = 1. / J;
      // F^{-T} = (1/J) [[F11, -F10], [-F01, F00]]
      const double FiT[4] = {F[3] * inv_J,
                             -F[2] * inv_J,
                             -F[1] * inv_J,
                             F[0] * inv_J};
      const double c      = lambda * logJ - mu;
      for (unsigned int i = 0; i < 4; ++i)
        P[i] = mu * F[i] + c * FiT[i];
      // tr C = |F|^2 + 1 (F33 = 1)
      const double trC =
        F[0] * F[0] + F[1] * F[1] + F[2] * F[2] + F[3] * F[3] + 1;
      energy = 0.5 * mu * (trC - 3 - 2 * logJ) + 0.5 * lambda * logJ * logJ;
    }

    PBX_REGISTER_BULK_LAW(
      NeoHookean,
      "neo-hookean",
      "compressible neo-Hookean, an elastic binder stand-in")
  } // namespace Material
} // namespace pbx
