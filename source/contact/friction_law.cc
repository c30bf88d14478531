#include <pbx/contact/friction_law.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <string>

namespace pbx
{
  namespace Contact
  {
    FrictionLaw::FrictionLaw(const FrictionParameters &parameters)
      : p(parameters)
      , inv_kt(1. / parameters.tangential_penalty)
    {
      AssertThrow(p.friction_coefficient >= 0,
                  dealii::ExcMessage(
                    "Contact: the friction coefficient must be >= 0."));
      AssertThrow(p.normal_penalty > 0 && p.tangential_penalty > 0,
                  dealii::ExcMessage(
                    "Contact: the penalties must be positive (Pa/m)."));
    }

    namespace
    {
      const char *subsection_names[] = {"Grain", "Matrix", "Interface"};

      /** A penalty entry: "auto" gives @p k0, else a positive number. */
      double
      read_penalty(dealii::ParameterHandler &prm,
                   const std::string        &entry,
                   const double              k0,
                   const std::string        &where)
      {
        const std::string text = prm.get(entry);
        if (text == "auto")
          return k0;
        double value = -1;
        try
          {
            value = dealii::Utilities::string_to_double(text);
          }
        catch (...)
          {
            value = -1;
          }
        AssertThrow(value > 0,
                    dealii::ExcMessage("Contact/" + where + "/" + entry +
                                       ": <" + text +
                                       "> is neither 'auto' nor a positive "
                                       "stiffness in Pa/m."));
        return value;
      }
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
        "interpenetration and rub with Coulomb friction (paper section 6). "
        "Nothing is allocated or computed for contact before the first "
        "face fails. Off: a failed face transmits nothing, not even "
        "compression (true/false).");
      prm.declare_entry(
        "Search margin",
        "0.25",
        dealii::Patterns::Double(0.01, 1),
        "Node-to-segment search: segment boxes are inflated by this "
        "fraction of the element size, and the search is rebuilt when a "
        "node of a contact surface has moved by half of it since the last "
        "build (dimensionless). Also the deepest penetration accepted as "
        "contact.");
      prm.declare_entry(
        "Release slip",
        "0.5",
        dealii::Patterns::Double(0.05, 1),
        "A node pair of a failed face interacts as a pair while its "
        "tangential separation is below this fraction of the face length; "
        "beyond, its two nodes use node-to-segment contact "
        "(dimensionless).");
      for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
        {
          prm.enter_subsection(subsection_names[t]);
          prm.declare_entry("Friction coefficient",
                            "0.5",
                            dealii::Patterns::Double(0),
                            "Coulomb friction coefficient mu of this "
                            "interface type (dimensionless; the paper gives "
                            "no value).");
          prm.declare_entry(
            "Normal penalty",
            "auto",
            dealii::Patterns::Anything(),
            "k_n: normal contact stiffness per unit area against "
            "interpenetration. auto: K0 = T_max/(eta0 Delta_nc) of the "
            "cohesive law of this type, so the stable step is unchanged. "
            "Units: Pa/m.");
          prm.declare_entry(
            "Tangential penalty",
            "auto",
            dealii::Patterns::Anything(),
            "k_t: tangential (stick) stiffness per unit area of the "
            "regularized Coulomb law. auto: K0 of the cohesive law of this "
            "type. Units: Pa/m.");
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }

    ContactLaws::ContactLaws(dealii::ParameterHandler     &prm,
                             const Cohesive::CohesiveLaws &cohesive_laws)
    {
      prm.enter_subsection("Contact");
      enabled       = prm.get_bool("Enabled");
      search_margin = prm.get_double("Search margin");
      release_slip  = prm.get_double("Release slip");
      for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
        {
          prm.enter_subsection(subsection_names[t]);
          const double k0 =
            cohesive_laws.law(t).parameters().initial_stiffness();
          FrictionParameters p;
          p.friction_coefficient = prm.get_double("Friction coefficient");
          p.normal_penalty =
            read_penalty(prm, "Normal penalty", k0, subsection_names[t]);
          p.tangential_penalty =
            read_penalty(prm, "Tangential penalty", k0, subsection_names[t]);
          laws[t] = FrictionLaw(p);
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }

    ContactLaws::ContactLaws(const std::array<FrictionParameters, 3> &p,
                             const bool                               enabled,
                             const double search_margin,
                             const double release_slip)
      : enabled(enabled)
      , search_margin(search_margin)
      , release_slip(release_slip)
      , laws{{FrictionLaw(p[0]), FrictionLaw(p[1]), FrictionLaw(p[2])}}
    {}

    bool
    ContactLaws::covered_by_cohesive_step(
      const Cohesive::CohesiveLaws &cohesive_laws) const
    {
      for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
        {
          const auto &c = cohesive_laws.law(t).parameters();
          if (laws[t].stiffness() >
              std::max(c.initial_stiffness(), c.initial_tangential_stiffness()))
            return false;
        }
      return true;
    }
  } // namespace Contact
} // namespace pbx
