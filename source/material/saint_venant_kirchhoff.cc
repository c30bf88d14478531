#include <pbx/base/parameter_file.h>
#include <pbx/material/saint_venant_kirchhoff.h>

#include <deal.II/base/exceptions.h>

namespace pbx
{
  namespace Material
  {
    SaintVenantKirchhoff::SaintVenantKirchhoff(const double youngs_modulus,
                                               const double poissons_ratio)
      : young(youngs_modulus)
      , lambda(youngs_modulus * poissons_ratio /
               ((1 + poissons_ratio) * (1 - 2 * poissons_ratio)))
      , mu(youngs_modulus / (2 * (1 + poissons_ratio)))
    {
      AssertThrow(youngs_modulus > 0 && poissons_ratio > -1 &&
                    poissons_ratio < 0.5,
                  dealii::ExcMessage(
                    "Saint Venant-Kirchhoff: need E > 0 and -1 < nu < 0.5."));
    }

    SaintVenantKirchhoff::SaintVenantKirchhoff(dealii::ParameterHandler &prm)
      : SaintVenantKirchhoff(prm.get_double("Young's modulus"),
                             prm.get_double("Poisson's ratio"))
    {}

    void
    SaintVenantKirchhoff::declare_parameters(dealii::ParameterHandler &prm,
                                             const std::string        &phase)
    {
      // HMX (paper Table 1) for grains; for the binder the instantaneous
      // moduli of the Prony series, G0 = 2.156 GPa and K = 3.65 GPa:
      // E = 9KG/(3K+G), nu = (3K-2G)/(2(3K+G)).
      const bool   binder = (phase == "Binder");
      const double G0 = 2.156e9, K = 3.65e9;
      const double E_binder  = 9 * K * G0 / (3 * K + G0);
      const double nu_binder = (3 * K - 2 * G0) / (2 * (3 * K + G0));
      prm.declare_entry("Young's modulus",
                        binder ? exact_string(E_binder) : "25.325e9",
                        dealii::Patterns::Double(0),
                        "Young's modulus E. Units: Pa.");
      prm.declare_entry("Poisson's ratio",
                        binder ? exact_string(nu_binder) : "0.25",
                        dealii::Patterns::Double(-1, 0.4999),
                        "Poisson's ratio nu, above -1 and at most 0.4999 "
                        "(the law is compressible; near 0.5 the bulk "
                        "modulus and the stable step run away). Units: "
                        "none.");
    }

    std::string
    SaintVenantKirchhoff::name() const
    {
      return "saint venant-kirchhoff";
    }

    double
    SaintVenantKirchhoff::dilatational_modulus() const
    {
      return lambda + 2 * mu;
    }

    double
    SaintVenantKirchhoff::youngs_modulus() const
    {
      return young;
    }

    double
    SaintVenantKirchhoff::shear_modulus() const
    {
      return mu;
    }

    std::string
    SaintVenantKirchhoff::compression_note() const
    {
      return "The Saint Venant-Kirchhoff law of that phase softens under "
             "large compression (under uniaxial strain its nominal stress "
             "peaks at a stretch of 1/sqrt(3) and falls to zero beyond it), "
             "so it cannot hold such a cell: the neo-hookean law can.";
    }

    namespace
    {
      /** P = F S(E) and W of one cell, for stress() and the lanes of
       * update(). */
      inline void
      svk_stress(const double  lambda,
                 const double  mu,
                 const double *F,
                 double       *P,
                 double       &energy)
      {
        // Green-Lagrange strain E = (F^T F - I)/2, in-plane block.
        const double E00 = 0.5 * (F[0] * F[0] + F[2] * F[2] - 1.);
        const double E11 = 0.5 * (F[1] * F[1] + F[3] * F[3] - 1.);
        const double E01 = 0.5 * (F[0] * F[1] + F[2] * F[3]);
        const double trE = E00 + E11;
        // Second Piola-Kirchhoff S = lambda tr(E) I + 2 mu E.
        const double S00 = lambda * trE + 2 * mu * E00;
        const double S11 = lambda * trE + 2 * mu * E11;
        const double S01 = 2 * mu * E01;
        // P = F S
        P[0]   = F[0] * S00 + F[1] * S01;
        P[1]   = F[0] * S01 + F[1] * S11;
        P[2]   = F[2] * S00 + F[3] * S01;
        P[3]   = F[2] * S01 + F[3] * S11;
        energy = 0.5 * lambda * trE * trE +
                 mu * (E00 * E00 + E11 * E11 + 2 * E01 * E01);
      }
    } // namespace

    void
    SaintVenantKirchhoff::stress(const double *F,
                                 double       *P,
                                 double       &energy) const
    {
      svk_stress(lambda, mu, F, P, energy);
    }

    void
    SaintVenantKirchhoff::update(const double, const CellBatch &batch) const
    {
      const double  l = lambda, m = mu;
      const double *F = batch.F;
      double       *P = batch.P, *W = batch.stored_energy;
      double       *D = batch.dissipation;
#pragma omp simd
      for (std::size_t c = 0; c < batch.n_cells; ++c)
        {
          svk_stress(l, m, F + 4 * c, P + 4 * c, W[c]);
          D[c] = 0;
        }
    }

    PBX_REGISTER_BULK_LAW(
      SaintVenantKirchhoff,
      "saint venant-kirchhoff",
      "hyperelastic S = lambda tr(E) I + 2 mu E (the grains)")
  } // namespace Material
} // namespace pbx
