#ifndef pbx_material_saint_venant_kirchhoff_h
#define pbx_material_saint_venant_kirchhoff_h

#include <pbx/material/bulk_law.h>

namespace pbx
{
  namespace Material
  {
    /**
     * Saint Venant-Kirchhoff hyperelasticity in plane strain (paper eqs.
     * 11-13):
     * @f[ E = \tfrac12 (F^T F - I),\quad S = \lambda\,\mathrm{tr}(E)\,I +
     *     2\mu E,\quad P = F S,\quad W = \tfrac{\lambda}{2}\mathrm{tr}(E)^2
     *     + \mu\, E:E, @f]
     * with E_33 = 0 (F_33 = 1), so tr and E:E involve the in-plane block
     * only. Used for the HMX grains and, with the instantaneous Prony moduli,
     * as the elastic stand-in of the binder.
     */
    class SaintVenantKirchhoff : public HyperelasticLaw
    {
    public:
      /** From Young's modulus (Pa) and Poisson's ratio. */
      SaintVenantKirchhoff(const double youngs_modulus,
                           const double poissons_ratio);

      explicit SaintVenantKirchhoff(dealii::ParameterHandler &prm);

      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &phase);

      std::string
      name() const override;

      double
      dilatational_modulus() const override;

      double
      youngs_modulus() const override;

      double
      shear_modulus() const override;

      /** The law softens under large compression: under uniaxial strain its
       * nominal stress peaks at a stretch of 1/sqrt(3) and falls to zero
       * beyond it. */
      std::string
      compression_note() const override;

      void
      stress(const double *F, double *P, double &energy) const override;

      /** stress() of every cell of @p batch, in SIMD lanes (the same
       * operations per cell, so the same bits). */
      void
      update(const double time_step, const CellBatch &batch) const override;

    private:
      double young;
      double lambda;
      double mu;
    };
  } // namespace Material
} // namespace pbx

#endif
