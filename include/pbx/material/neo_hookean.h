#ifndef pbx_material_neo_hookean_h
#define pbx_material_neo_hookean_h

#include <pbx/material/bulk_law.h>

namespace pbx
{
  namespace Material
  {
    /**
     * Compressible neo-Hookean hyperelasticity in plane strain:
     * @f[ W = \tfrac{\mu}{2}(\mathrm{tr}\,C - 3 - 2\ln J)
     *       + \tfrac{\lambda}{2}(\ln J)^2,\qquad
     *     P = \mu (F - F^{-T}) + \lambda \ln J\, F^{-T}, @f]
     * with F_33 = 1. Its small-strain moduli are lambda and mu; unlike Saint
     * Venant-Kirchhoff it stiffens without bound as J -> 0, so a compressed
     * element cannot collapse. The elastic stand-in of the binder, with the
     * instantaneous Prony moduli G0 = 2.156 GPa and K = 3.65 GPa (lambda =
     * K - 2 G0/3).
     */
    class NeoHookean : public HyperelasticLaw
    {
    public:
      NeoHookean(const double bulk_modulus, const double shear_modulus);

      explicit NeoHookean(dealii::ParameterHandler &prm);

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

      void
      stress(const double *F, double *P, double &energy) const override;

    private:
      double lambda;
      double mu;
    };
  } // namespace Material
} // namespace pbx

#endif
