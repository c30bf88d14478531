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
    BulkLaw::shear_modulus() const
    {
      // M/E = r = (1 - nu)/((1 + nu)(1 - 2 nu)) solved for nu.
      const double E = youngs_modulus();
      const double r = dilatational_modulus() / E;
      const double nu =
        ((1 - r) + std::sqrt(std::max(0., (r - 1) * (9 * r - 1)))) / (4 * r);
      return E / (2 * (1 + nu));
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
      namespace
      {
        std::map<std::string, std::pair<Declarer, Creator>> &
        registry()
        {
          static std::map<std::string, std::pair<Declarer, Creator>> r;
          return r;
        }
      } // namespace

      bool
      register_law(const std::string &name,
                   const Declarer    &declarer,
                   const Creator     &creator)
      {
        registry()[name] = {declarer, creator};
        return true;
      }

      std::string
      names()
      {
        std::string result;
        for (const auto &entry : registry())
          result += (result.empty() ? "" : "|") + entry.first;
        return result;
      }

      void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &phase)
      {
        for (const auto &entry : registry())
          entry.second.first(prm, phase);
      }

      std::unique_ptr<BulkLaw>
      create(const std::string &name, dealii::ParameterHandler &prm)
      {
        const auto it = registry().find(name);
        AssertThrow(it != registry().end(),
                    dealii::ExcMessage("Unknown bulk law <" + name +
                                       ">; known laws: " + names()));
        return it->second.second(prm);
      }
    } // namespace BulkLawFactory
  }   // namespace Material
} // namespace pbx
