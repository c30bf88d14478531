#ifndef pbx_microstructure_circles_h
#define pbx_microstructure_circles_h

#include <pbx/microstructure/microstructure.h>

#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    /** A circle (m). */
    struct Circle
    {
      double x, y, radius;
    };

    /**
     * Circular grains listed in the parameter file, in binder. With periodic
     * sides a grain that crosses x = 0 or x = L wraps around (if "Wrap in x"
     * is set).
     */
    class Circles : public Microstructure
    {
    public:
      Circles(dealii::ParameterHandler &prm, const double side_length);

      /** Construct from a list directly. */
      Circles(const std::vector<Circle> &circles,
              const double               side_length,
              const bool                 wrap_x);

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      std::string
      description() const override;

      Phase
      phase_at(const double x, const double y) const override;

      int
      grain_at(const double x, const double y) const override;

      Request
      request() const override;

      const std::vector<Circle> &
      get_circles() const
      {
        return circles;
      }

      /** Parse "x, y, r; x, y, r; ..." (m). Throws with a message on error. */
      static std::vector<Circle>
      parse(const std::string &text);

    private:
      void
      check() const;

      std::vector<Circle> circles;
      double              side_length;
      bool                wrap_x;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
