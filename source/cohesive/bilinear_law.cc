#include <pbx/base/parameter_file.h>
#include <pbx/cohesive/bilinear_law.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <cstdint>

namespace pbx
{
  namespace Cohesive
  {
    std::string
    type_name(const unsigned int type)
    {
      static const char *names[] = {"grain", "matrix", "interface"};
      AssertIndexRange(type, n_interface_types);
      return names[type];
    }

    BilinearLaw::BilinearLaw(const BilinearParameters &parameters)
      : p(parameters)
      , inv_dnc(1. / p.critical_normal_separation)
      , inv_dtc(1. / p.critical_tangential_separation)
      , dnc_over_dtc(p.critical_normal_separation /
                     p.critical_tangential_separation)
      , k0(p.initial_stiffness())
      , phi0(p.fracture_energy())
      , undamaged_secant(p.maximum_traction * (1. - p.eta0) /
                         (p.eta0 * (1. - p.eta0)))
    {
      AssertThrow(p.critical_normal_separation > 0 &&
                    p.critical_tangential_separation > 0 &&
                    p.maximum_traction > 0,
                  dealii::ExcMessage("Cohesive law: critical separations and "
                                     "maximum traction must be positive."));
      AssertThrow(p.eta0 > 0 && p.eta0 < 1,
                  dealii::ExcMessage(
                    "Cohesive law: eta0 must lie strictly between 0 and 1."));
    }

    namespace
    {
      // Paper Table 2: Delta_nc = Delta_tc (m), T_max (Pa).
      const double default_separation[] = {5.0e-6, 10.0e-6, 4.62e-6};
      const double default_traction[]   = {100.0e6, 38.4e6, 35.0e6};
      const char  *subsection_names[]   = {"Grain", "Matrix", "Interface"};

      BilinearParameters
      read(dealii::ParameterHandler &prm, const double eta0)
      {
        BilinearParameters p;
        p.critical_normal_separation =
          prm.get_double("Critical normal separation");
        p.critical_tangential_separation =
          prm.get_double("Critical tangential separation");
        p.maximum_traction = prm.get_double("Maximum traction");
        p.eta0             = eta0;
        return p;
      }
    } // namespace

    void
    CohesiveLaws::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Cohesive law");
      prm.declare_entry(
        "Eta0",
        "0.001",
        dealii::Patterns::Double(1e-8, 0.5),
        "Initial stiffness parameter eta0 of the bilinear law "
        "(dimensionless): the effective separation at peak traction. The "
        "initial stiffness is K0 = T_max/(eta0 Delta_nc); a smaller eta0 "
        "makes stiffer surfaces and a smaller stable time step.");
      prm.declare_entry(
        "Initially failed fraction",
        "0",
        dealii::Patterns::Double(0, 1),
        "Fraction of all cohesive faces that are failed at t = 0, picked at "
        "random (Failure seed): a pre-cracked specimen, and the way "
        "contrib/benchmark measures contact on many broken faces. Their "
        "fracture energy is not booked (it was spent before the run); with "
        "Contact/Enabled they are in contact from the start (dimensionless).");
      prm.declare_entry("Failure seed",
                        "1",
                        dealii::Patterns::Integer(0),
                        "Seed of the choice of the initially failed faces "
                        "(integer).");
      for (unsigned int t = 0; t < n_interface_types; ++t)
        {
          prm.enter_subsection(subsection_names[t]);
          prm.declare_entry(
            "Critical normal separation",
            exact_string(default_separation[t]),
            dealii::Patterns::Double(0),
            "Delta_nc: normal separation at which the surface fails in pure "
            "mode I. Units: m.");
          prm.declare_entry(
            "Critical tangential separation",
            exact_string(default_separation[t]),
            dealii::Patterns::Double(0),
            "Delta_tc: tangential separation at which the surface fails in "
            "pure mode II. Units: m.");
          prm.declare_entry("Maximum traction",
                            exact_string(default_traction[t]),
                            dealii::Patterns::Double(0),
                            "T_max: peak traction of the law. Units: Pa. The "
                            "fracture energy is T_max Delta_nc / 2.");
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }

    CohesiveLaws::CohesiveLaws(dealii::ParameterHandler &prm)
      : laws([&prm]() {
        prm.enter_subsection("Cohesive law");
        const double                      eta0 = prm.get_double("Eta0");
        std::array<BilinearParameters, 3> p;
        for (unsigned int t = 0; t < n_interface_types; ++t)
          {
            prm.enter_subsection(subsection_names[t]);
            p[t] = read(prm, eta0);
            prm.leave_subsection();
            AssertThrow(p[t].critical_normal_separation > 0 &&
                          p[t].critical_tangential_separation > 0 &&
                          p[t].maximum_traction > 0,
                        dealii::ExcMessage(
                          std::string("Cohesive law/") + subsection_names[t] +
                          ": separations and Maximum traction must be > 0."));
          }
        prm.leave_subsection();
        return std::array<BilinearLaw, 3>{
          {BilinearLaw(p[0]), BilinearLaw(p[1]), BilinearLaw(p[2])}};
      }())
    {
      prm.enter_subsection("Cohesive law");
      initially_failed_fraction = prm.get_double("Initially failed fraction");
      failure_seed = static_cast<unsigned int>(prm.get_integer("Failure seed"));
      prm.leave_subsection();
    }

    bool
    CohesiveLaws::initially_failed(const double x, const double y) const
    {
      if (!(initially_failed_fraction > 0))
        return false;
      // splitmix64 of the mid-point in nanometres and the seed
      const auto mix = [](std::uint64_t z) {
        z += 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
      };
      const auto nm = [](const double v) {
        return static_cast<std::uint64_t>(std::llround(v * 1e9) + (1LL << 40));
      };
      const std::uint64_t z =
        mix(mix(mix(failure_seed) ^ nm(x)) ^ (nm(y) << 1));
      return static_cast<double>(z >> 11) * 0x1.0p-53 <
             initially_failed_fraction;
    }
  } // namespace Cohesive
} // namespace pbx
