#ifndef pbx_contact_contact_laws_h
#define pbx_contact_contact_laws_h

#include <pbx/cohesive/bilinear_law.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <limits>

namespace pbx
{
  /**
   * Contact and Coulomb friction on failed cohesive faces and on free
   * surfaces, enforced kinematically (doc/contact.md).
   */
  namespace Contact
  {
    /**
     * The parameters of the contact module (subsection "Contact"): the
     * Coulomb coefficient of each interface type and the switches of the
     * search and the corrector.
     */
    class ContactLaws
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      explicit ContactLaws(dealii::ParameterHandler &prm);

      /** Directly from the friction coefficients (for tests). */
      explicit ContactLaws(const std::array<double, 3> &friction_coefficients,
                           const bool                   enabled       = true,
                           const double                 search_margin = 0.25,
                           const double                 release_slip  = 0.5,
                           const unsigned int           sweeps = default_sweeps,
                           const double tolerance = default_tolerance);

      static constexpr unsigned int default_sweeps    = 8;
      static constexpr double       default_tolerance = 0.05;

      /** Coulomb coefficient mu of interface type @p type. */
      double
      friction_coefficient(const unsigned int type) const
      {
        return mu[type];
      }

      /** Whether contact is computed at all. */
      bool enabled = true;

      /**
       * Margin of the contact search as a fraction of the element size: the
       * segment boxes are inflated by it, the search is rebuilt when a node
       * has moved by half of it, and a node deeper behind a segment than it
       * is not caught by that segment.
       */
      double search_margin = 0.25;

      /**
       * Tangential separation, as a fraction of the face length, beyond
       * which the node pair of a failed face hands over to node-to-segment
       * contact for good.
       */
      double release_slip = 0.5;

      /**
       * Depth (m) beyond which a node of a held pair that has entered a cell
       * meeting its own cell at a vertex only is held against that cell's
       * failed sides at the vertex; shallower overlaps there are those of
       * the faces' compression under K0, which intact material has too.
       */
      double vertex_depth = 1e-6;

      /**
       * Separation (m) of a node pair from which its face joins the holds
       * across vertices before it fails (Cohesive::CohesiveForces::
       * watch_damage()); infinite (the default): failed faces only.
       */
      double damaged_separation = std::numeric_limits<double>::infinity();

      /** Largest number of Jacobi sweeps of the impulse corrector per
       * step. */
      unsigned int sweeps = default_sweeps;

      /**
       * The sweeps of a step stop when no velocity changed by more than
       * this fraction of the largest approach velocity the step corrects.
       */
      double tolerance = default_tolerance;

    private:
      std::array<double, Cohesive::n_interface_types> mu = {{0.5, 0.5, 0.5}};
    };
  } // namespace Contact
} // namespace pbx

#endif
