#ifndef pbx_microstructure_generated_grains_h
#define pbx_microstructure_generated_grains_h

#include <pbx/microstructure/grain_packing.h>
#include <pbx/microstructure/grain_set.h>
#include <pbx/microstructure/microstructure.h>
#include <pbx/microstructure/size_distribution.h>

#include <memory>
#include <string>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Base of the random grain generators ("normal circles", "bimodal
     * circles", "diamonds", "multifaceted"). Grains are generated on a
     * periodic rectangle around the square (periodic in x with the side
     * length as period when "Wrap in x" is set, otherwise with a margin of
     * more than a grain around the square, so that the square sees an
     * unbiased cut of the packing), never overlap, and are finally scaled
     * by one common factor so that the grain volume fraction measured on the
     * crossed-triangle mesh of element size "Mesh element size" equals the
     * target to within one triangle.
     *
     * Grain sizes are equivalent diameters d = sqrt(4 A / pi) of a grain of
     * area A, drawn from the requested distribution truncated to
     * ["Minimum diameter", mean + 4 SD], until the grains fill the target
     * area fraction.
     */
    class GeneratedGrains : public Microstructure
    {
    public:
      /** Parameters every generator has. */
      struct Options
      {
        /** Target grain area fraction. */
        double volume_fraction;
        /** Seed of the random numbers. */
        std::uint64_t seed;
        /** Grains continue across x = 0 and x = L. */
        bool wrap_x;
        /** Element size of the mesh the volume fraction is measured on (m). */
        double element_size;
        /** Smallest grain diameter (m). */
        double minimum_diameter;
      };

      /** Declare the parameters of Options (in the current subsection). */
      static void
      declare_common_parameters(dealii::ParameterHandler &prm,
                                const double default_volume_fraction);

      /** Read the parameters of Options (from the current subsection). */
      static Options
      read_common_parameters(dealii::ParameterHandler &prm);

      /**
       * Declare "Mean diameter" and "Diameter SD" of a normal size
       * distribution (in the current subsection).
       */
      static void
      declare_normal_size(dealii::ParameterHandler &prm);

      std::string
      description() const override;

      Phase
      phase_at(const double x, const double y) const override;

      int
      grain_at(const double x, const double y) const override;

      Request
      request() const override;

      /** The grains. */
      const GrainSet &
      grain_set() const
      {
        return *grains;
      }

      /** Options it was generated with. */
      const Options &
      get_options() const
      {
        return options;
      }

    protected:
      /**
       * The normal size distribution of declare_normal_size(), truncated to
       * [Minimum diameter, mean + 4 SD].
       */
      SizeDistribution
      read_normal_size(dealii::ParameterHandler &prm) const;

      /** @p name: type name, used in messages. */
      GeneratedGrains(const std::string &name,
                      const double       side_length,
                      const Options     &options);

      /**
       * Fill the square with circles or diamonds of @p distribution by
       * growth with overlap removal (GrainPacking), then tune the scale.
       * @p packing_limit: the area fraction that no packing of this shape
       * can exceed (targets above it are refused at once).
       */
      void
      generate_packing(const GrainPacking::Shape shape,
                       const SizeDistribution   &distribution,
                       const double              packing_limit);

      /**
       * Fill the square with convex polygons: the power diagram of a circle
       * packing with the sizes of @p distribution, each cell shrunk about
       * its centroid.
       */
      void
      generate_cells(const SizeDistribution &distribution);

      /** Refuse distributions whose grains cannot fit into the square. */
      void
      check_fits(const SizeDistribution &distribution,
                 const double            extent_per_diameter) const;

      std::string               name;
      double                    side_length;
      Options                   options;
      std::unique_ptr<GrainSet> grains;
      Request                   requested;
      std::string               details;

    private:
      /** Periods of the generation rectangle for grains of up to
       * @p extent (m) from their reference point. */
      std::array<double, 2>
      periods(const double extent) const;

      /** Tune the scale on the mesh to within @p tolerance of the target
       * fraction without exceeding @p s_max; true on success. */
      bool
      tune(const double s_max, const double tolerance);
    };
  } // namespace Microstructure
} // namespace pbx

#endif
