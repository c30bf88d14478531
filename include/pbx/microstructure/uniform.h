#ifndef pbx_microstructure_uniform_h
#define pbx_microstructure_uniform_h

#include <pbx/microstructure/microstructure.h>

namespace pbx
{
  namespace Microstructure
  {
    /** The whole square is one phase (all grain or all binder). */
    class Uniform : public Microstructure
    {
    public:
      Uniform(dealii::ParameterHandler &prm, const double side_length);

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      std::string
      description() const override;

      Phase
      phase_at(const double x, const double y) const override;

      Request
      request() const override;

    private:
      Phase phase;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
