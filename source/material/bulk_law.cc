#include <pbx/material/bulk_law.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace pbx
{
  namespace Material
  {
    double
    BulkLaw::poissons_ratio() const
    {
      // M/E = r = (1 - nu)/((1 + nu)(1 - 2 nu)) solved for nu.
      const double r = dilatational_modulus() / youngs_modulus();
      return ((1 - r) + std::sqrt(std::max(0., (r - 1) * (9 * r - 1)))) /
             (4 * r);
    }

    double
    BulkLaw::shear_modulus() const
    {
      return youngs_modulus() / (2 * (1 + poissons_ratio()));
    }


    void
    HyperelasticLaw::update(const double, const CellBatch &batch) const
    {
      for (std::size_t c = 0; c < batch.n_cells; ++c)
        {
          stress(batch.F + 4 * c, batch.P + 4 * c, batch.stored_energy[c]);
          batch.dissipation[c] = 0;
        }
    }


    namespace BulkLawFactory
    {
      Registry<Declarer, Creator> &
      registry()
      {
        static Registry<Declarer, Creator> r("bulk law");
        return r;
      }

      std::string
      names()
      {
        return registry().names();
      }

      void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &phase)
      {
        for (const auto &[name, entry] : registry().entries())
          entry.declarer(prm, phase);
      }

      std::unique_ptr<BulkLaw>
      create(const std::string &name, dealii::ParameterHandler &prm)
      {
        return registry().get(name).creator(prm);
      }
    } // namespace BulkLawFactory
  }   // namespace Material
} // namespace pbx
