#include <pbx/contact/contact_laws.h>

#include <deal.II/base/exceptions.h>

#include <limits>

namespace pbx
{
  namespace Contact
  {
    namespace
    {
      const char *subsection_names[] = {"Grain", "Matrix", "Interface"};
    } // namespace

    void
    ContactLaws::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      prm.declare_entry(
        "Enabled",
        "true",
        dealii::Patterns::Bool(),
        "Whether failed cohesive faces and free surfaces resist "
        "interpenetration and rub with Coulomb friction (paper section 6), "
        "by velocity corrections that conserve momentum and add nothing to "
        "the stable step. Nothing is allocated or computed for contact "
        "before the first face fails. Off: a failed face transmits nothing, "
        "not even compression (true/false).");
      prm.declare_entry(
        "Search margin",
        "0.25",
        dealii::Patterns::Double(0.01, 1),
        "Node-to-segment search: segment boxes are inflated by this "
        "fraction of the element size, and the search is rebuilt when a "
        "node of a contact surface has moved by half of it since the last "
        "build. Also the deepest penetration a segment catches "
        "(dimensionless).");
      prm.declare_entry(
        "Release slip",
        "0.5",
        dealii::Patterns::Double(0.05, 1),
        "A node pair of a failed face is held as a pair while its "
        "tangential separation is below this fraction of the face length; "
        "beyond, its two nodes use node-to-segment contact for good "
        "(dimensionless).");
      prm.declare_entry(
        "Vertex depth",
        "1e-6",
        dealii::Patterns::Double(0),
        "Where failed faces meet at a vertex, the node pairs hold each cell "
        "against its edge neighbours only; a node of such a pair that has "
        "entered a cell meeting its own at the vertex only, deeper than "
        "this, is held against that cell's failed sides. Shallower "
        "overlaps are those of the faces' compression under K0, which "
        "intact material has too (m).");
      prm.declare_entry(
        "Vertex holds before failure",
        "false",
        dealii::Patterns::Bool(),
        "Whether the holds across vertices (Vertex depth) start before the "
        "faces fail: a face joins them once one of its node pairs may have "
        "separated by more than Damaged separation, its pairs still "
        "carrying the cohesive law. Off (contact on failed faces only, as "
        "the paper describes it): a face slides by up to Delta_tc (5-10 um) "
        "before it fails, the nodes at its ends enter the cells across its "
        "vertices by as much, and those overlaps, held as they are when the "
        "faces fail, make the softening of confined runs. On: cells do not "
        "pass through each other, but a crack that zigzags along the mesh "
        "cannot slide to failure in compression without opening, and almost "
        "no face fails (doc/contact.md, \"Overlaps made before failure\"; "
        "contact then costs several times as much) (true/false).");
      prm.declare_entry(
        "Damaged separation",
        "2.5e-7",
        dealii::Patterns::Double(0),
        "With Vertex holds before failure, the separation of a node pair "
        "from which its face joins the holds across vertices, judged from "
        "its damage as lambda_max max(Delta_nc, Delta_tc). The default is a "
        "quarter of Vertex depth: a node deeper than the depth inside a "
        "cell across a vertex has separated from that cell's node there by "
        "more than the depth along every chain of faces around the vertex "
        "between the two, so by more than a quarter of it at one face of a "
        "chain of up to four (m).");
      prm.declare_entry(
        "Sweeps",
        "8",
        dealii::Patterns::Integer(1, 50),
        "Largest number of Jacobi sweeps of the impulse corrector per step; "
        "contacts that share a node converge towards the coupled solution "
        "with each sweep, from below (what the sweeps leave is held, not "
        "pushed out, in later steps).");
      prm.declare_entry(
        "Tolerance",
        "0.05",
        dealii::Patterns::Double(1e-8, 1),
        "The sweeps of a step stop when no contact velocity changed by more "
        "than this fraction of the largest approach velocity the step "
        "corrects (dimensionless).");
      for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
        {
          prm.enter_subsection(subsection_names[t]);
          prm.declare_entry("Friction coefficient",
                            "0.5",
                            dealii::Patterns::Double(0),
                            "Coulomb friction coefficient mu of this "
                            "interface type (dimensionless; the paper gives "
                            "no value).");
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }

    ContactLaws::ContactLaws(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      enabled            = prm.get_bool("Enabled");
      search_margin      = prm.get_double("Search margin");
      release_slip       = prm.get_double("Release slip");
      vertex_depth       = prm.get_double("Vertex depth");
      damaged_separation = prm.get_bool("Vertex holds before failure") ?
                             prm.get_double("Damaged separation") :
                             std::numeric_limits<double>::infinity();
      sweeps             = prm.get_integer("Sweeps");
      tolerance          = prm.get_double("Tolerance");
      for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
        {
          prm.enter_subsection(subsection_names[t]);
          mu[t] = prm.get_double("Friction coefficient");
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }

    ContactLaws::ContactLaws(const std::array<double, 3> &friction_coefficients,
                             const bool                   enabled,
                             const double                 search_margin,
                             const double                 release_slip,
                             const unsigned int           sweeps,
                             const double                 tolerance)
      : enabled(enabled)
      , search_margin(search_margin)
      , release_slip(release_slip)
      , sweeps(sweeps)
      , tolerance(tolerance)
      , mu(friction_coefficients)
    {
      for (const double m : mu)
        AssertThrow(m >= 0,
                    dealii::ExcMessage(
                      "Contact: the friction coefficient must be >= 0."));
      AssertThrow(sweeps >= 1,
                  dealii::ExcMessage("Contact: at least one sweep."));
      AssertThrow(tolerance > 0 && tolerance <= 1,
                  dealii::ExcMessage(
                    "Contact: the sweep tolerance must be in (0, 1]."));
    }
  } // namespace Contact
} // namespace pbx
