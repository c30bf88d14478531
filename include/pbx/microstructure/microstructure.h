#ifndef pbx_microstructure_microstructure_h
#define pbx_microstructure_microstructure_h

#include <pbx/base/registry.h>

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>

namespace pbx
{
  namespace Microstructure
  {
    /** Material ids of the two phases (the cell's material_id). */
    enum Phase : unsigned int
    {
      binder = 0,
      grain  = 1
    };

    /**
     * What a microstructure was asked to be, for comparison with what the
     * mesh measures. NaN where a request does not apply.
     */
    struct Request
    {
      double volume_fraction = std::numeric_limits<double>::quiet_NaN();
      double diameter_mean   = std::numeric_limits<double>::quiet_NaN();
      double diameter_sd     = std::numeric_limits<double>::quiet_NaN();
    };

    /**
     * A two-phase microstructure on the square [0, L]^2 (m). The mesh samples
     * it at every triangle's centroid.
     */
    class Microstructure
    {
    public:
      virtual ~Microstructure() = default;

      /** One line saying what this microstructure is. */
      virtual std::string
      description() const = 0;

      /** Phase at the point (x, y) (m). */
      virtual Phase
      phase_at(const double x, const double y) const = 0;

      /**
       * Label (0, 1, ...) of the grain containing (x, y), or -1 in the
       * binder. Used for grain statistics; the default treats all grain as
       * one grain.
       */
      virtual int
      grain_at(const double x, const double y) const
      {
        return phase_at(x, y) == grain ? 0 : -1;
      }

      /** What was requested (for the statistics report). */
      virtual Request
      request() const
      {
        return {};
      }
    };


    /**
     * Registry of microstructure types, chosen by "Type" in subsection
     * "Microstructure". A type registers itself with
     * PBX_REGISTER_MICROSTRUCTURE at the bottom of its .cc file with a
     * description, declares its
     * parameters in a subsection named after it, and is constructed from
     * (ParameterHandler&, side length in m) inside that subsection.
     */
    namespace Factory
    {
      using Declarer = std::function<void(dealii::ParameterHandler &)>;
      using Creator  = std::function<
        std::unique_ptr<Microstructure>(dealii::ParameterHandler &, double)>;

      /** The registry of microstructure types. */
      Registry<Declarer, Creator> &
      registry();

      /** Declare subsection "Microstructure" with every registered type. */
      void
      declare_parameters(dealii::ParameterHandler &prm);

      /**
       * Create the selected microstructure for a square of side @p L (m)
       * meshed with element size @p h (m). A type that measures itself on
       * the mesh reads 'Mesh element size'; it is set here to @p h so that
       * the microstructure and the solver see the same mesh.
       */
      std::unique_ptr<Microstructure>
      create(dealii::ParameterHandler &prm,
             const double              side_length,
             const double              element_size);
    } // namespace Factory
  }   // namespace Microstructure
} // namespace pbx

/** Register a microstructure class under @p typename_ with a one-line
 * description. */
#define PBX_REGISTER_MICROSTRUCTURE(classname, typename_, description) \
  namespace                                                            \
  {                                                                    \
    const bool pbx_microstructure_registered_##classname =             \
      pbx::Microstructure::Factory::registry().add(                    \
        typename_,                                                     \
        description,                                                   \
        [](dealii::ParameterHandler &prm) {                            \
          prm.enter_subsection(typename_);                             \
          classname::declare_parameters(prm);                          \
          prm.leave_subsection();                                      \
        },                                                             \
        [](dealii::ParameterHandler &prm, const double side_length)    \
          -> std::unique_ptr<pbx::Microstructure::Microstructure> {    \
          prm.enter_subsection(typename_);                             \
          auto m = std::make_unique<classname>(prm, side_length);      \
          prm.leave_subsection();                                      \
          return m;                                                    \
        });                                                            \
  }

#endif
