#ifndef pbx_material_bulk_law_h
#define pbx_material_bulk_law_h

#include <pbx/base/registry.h>

#include <deal.II/base/parameter_handler.h>

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace pbx
{
  namespace Material
  {
    /**
     * The cells of one bulk law, as flat arrays, handed to BulkLaw::update()
     * once per time step. The deformation gradient is the in-plane part of F
     * (plane strain, F33 = 1), stored row major: (F_xx, F_xy, F_yx, F_yy).
     * All arrays have n_cells entries (times the per-cell width).
     */
    struct CellBatch
    {
      std::size_t n_cells = 0;
      /** Current deformation gradient, 4 per cell. */
      const double *F = nullptr;
      /** Deformation gradient of the previous step, 4 per cell. */
      const double *F_old = nullptr;
      /** Cell temperature (K), 1 per cell. */
      const double *temperature = nullptr;
      /** History, BulkLaw::history_size(n_cells) values in the layout of
       * BulkLaw::history_index() (may be null if there is none). */
      double *history = nullptr;
      /** Output: first Piola-Kirchhoff stress (Pa), 4 per cell, row major. */
      double *P = nullptr;
      /** Output: stored (recoverable) energy per reference volume (J/m^3). */
      double *stored_energy = nullptr;
      /** Output: energy dissipated in this step per reference volume (J/m^3).
       */
      double *dissipation = nullptr;
    };

    /**
     * Interface of a bulk constitutive law. A law is selected per phase by
     * name ("Bulk law" in the phase's subsection) and declares its own
     * parameters in a subsection of that phase named after the law.
     */
    class BulkLaw
    {
    public:
      virtual ~BulkLaw() = default;

      /** Name under which the law is registered. */
      virtual std::string
      name() const = 0;

      /**
       * Instantaneous (unrelaxed) P-wave modulus lambda + 2 mu (Pa), used
       * for the stable time step.
       */
      virtual double
      dilatational_modulus() const = 0;

      /** Instantaneous Young's modulus (Pa), for the cohesive-zone checks. */
      virtual double
      youngs_modulus() const = 0;

      /**
       * Instantaneous Poisson's ratio, derived from youngs_modulus() and
       * dilatational_modulus() of an isotropic solid.
       */
      double
      poissons_ratio() const;

      /**
       * Instantaneous shear modulus (Pa). The default derives it from
       * youngs_modulus() and poissons_ratio().
       */
      virtual double
      shear_modulus() const;

      /**
       * What the law cannot follow under large compression, in a sentence
       * for the message of a run that stops on a squeezed or inverted cell
       * of its phase; empty where there is nothing to say.
       */
      virtual std::string
      compression_note() const
      {
        return "";
      }

      /** Number of history values stored per cell (0: none allocated). */
      virtual unsigned int
      n_history_values() const
      {
        return 0;
      }

      /**
       * Cells whose histories are stored interleaved, value by value, in
       * blocks (1: each cell's history is contiguous). A law that updates
       * the cells of a block side by side in SIMD lanes reads each history
       * value of the block's cells as one contiguous vector.
       */
      virtual unsigned int
      history_block() const
      {
        return 1;
      }

      /** Number of history values of a batch of @p n_cells cells: its cells
       * rounded up to whole blocks of history_block(). */
      std::size_t
      history_size(const std::size_t n_cells) const
      {
        const std::size_t b = history_block();
        return std::size_t(n_history_values()) * ((n_cells + b - 1) / b * b);
      }

      /** Index of value @p j of cell @p c in a batch's history. */
      std::size_t
      history_index(const std::size_t c, const unsigned int j) const
      {
        const std::size_t b = history_block();
        return (c / b) * b * n_history_values() + j * b + c % b;
      }

      /** Initialize the history of @p n_cells cells at rest (history_size()
       * values, the cells that round the last block up included). */
      virtual void
      initialize_history(double *history, const std::size_t n_cells) const
      {
        (void)history;
        (void)n_cells;
      }

      /** Throw, saying why, if the law cannot be used at @p temperature
       * (K). The default accepts every temperature. */
      virtual void
      check_temperature(const double temperature) const
      {
        (void)temperature;
      }

      /**
       * Advance the cells of the batch over a step of length @p time_step
       * (s): compute the stress at the new deformation and update history.
       */
      virtual void
      update(const double time_step, const CellBatch &batch) const = 0;
    };


    /**
     * A hyperelastic law without history: update() evaluates stress() on
     * every cell of the batch and dissipates nothing.
     */
    class HyperelasticLaw : public BulkLaw
    {
    public:
      /** P (4, row major) and energy density W of one deformation gradient. */
      virtual void
      stress(const double *F, double *P, double &energy) const = 0;

      void
      update(const double time_step, const CellBatch &batch) const override;
    };


    /**
     * Registry of bulk laws: each law registers a description, a function
     * that declares its parameters and one that creates it from them. Laws
     * register themselves with PBX_REGISTER_BULK_LAW at the bottom of their
     * .cc file.
     */
    namespace BulkLawFactory
    {
      /** Declares the law's parameters (inside the phase's subsection). */
      using Declarer =
        std::function<void(dealii::ParameterHandler &, const std::string &)>;
      /** Creates the law from the parsed parameters. */
      using Creator =
        std::function<std::unique_ptr<BulkLaw>(dealii::ParameterHandler &)>;

      /** The registry of bulk laws. */
      Registry<Declarer, Creator> &
      registry();

      /** All registered names, separated by '|' (for Patterns::Selection). */
      std::string
      names();

      /**
       * Declare the parameters of every registered law inside the current
       * subsection; @p phase ("Grain" or "Binder") selects the defaults.
       */
      void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &phase);

      /** Create the law @p name from the current subsection. */
      std::unique_ptr<BulkLaw>
      create(const std::string &name, dealii::ParameterHandler &prm);
    } // namespace BulkLawFactory
  }   // namespace Material
} // namespace pbx

/**
 * Register a bulk law class with a one-line description. The class needs a
 * static declare_parameters(ParameterHandler&, const std::string &phase)
 * and a constructor from ParameterHandler& (reading its own subsection).
 */
#define PBX_REGISTER_BULK_LAW(classname, lawname, description)        \
  namespace                                                           \
  {                                                                   \
    const bool pbx_bulk_law_registered_##classname =                  \
      pbx::Material::BulkLawFactory::registry().add(                  \
        lawname,                                                      \
        description,                                                  \
        [](dealii::ParameterHandler &prm, const std::string &phase) { \
          prm.enter_subsection(lawname);                              \
          classname::declare_parameters(prm, phase);                  \
          prm.leave_subsection();                                     \
        },                                                            \
        [](dealii::ParameterHandler &prm)                             \
          -> std::unique_ptr<pbx::Material::BulkLaw> {                \
          prm.enter_subsection(lawname);                              \
          auto law = std::make_unique<classname>(prm);                \
          prm.leave_subsection();                                     \
          return law;                                                 \
        });                                                           \
  }

#endif
