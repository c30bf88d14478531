#include <pbx/microstructure/size_distribution.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <sstream>

namespace pbx
{
  namespace Microstructure
  {
    namespace
    {
      double
      normal_density(const double x, const double mean, const double sd)
      {
        const double z = (x - mean) / sd;
        return std::exp(-0.5 * z * z) / (sd * std::sqrt(2.0 * M_PI));
      }

      std::string
      micrometres(const double x)
      {
        std::ostringstream s;
        s << x * 1e6 << " um";
        return s.str();
      }
    } // namespace

    SizeDistribution::SizeDistribution(const std::vector<Mode> &modes,
                                       const double             minimum,
                                       const double             maximum,
                                       const std::string       &name)
      : modes(modes)
      , lower(minimum)
      , upper(maximum)
    {
      AssertThrow(!modes.empty(),
                  dealii::ExcMessage(name + ": no size distribution given."));
      for (const Mode &m : modes)
        {
          AssertThrow(m.mean > 0 && m.sd >= 0,
                      dealii::ExcMessage(
                        name + ": a mean diameter of " + micrometres(m.mean) +
                        " with SD " + micrometres(m.sd) +
                        " is not a size distribution; give a positive mean "
                        "and a non-negative SD (m)."));
          AssertThrow(m.area_share >= 0 && m.area_share <= 1,
                      dealii::ExcMessage(
                        name + ": the share of a size mode must lie in "
                               "[0, 1]."));
        }
      AssertThrow(lower < upper,
                  dealii::ExcMessage(
                    name + ": the minimum diameter " + micrometres(lower) +
                    " is not below the largest allowed diameter " +
                    micrometres(upper) +
                    "; lower the minimum diameter or use larger grains."));

      // Number weights from area shares: a mode with mean square diameter
      // <d^2> needs share / <d^2> grains per unit area.
      double sum = 0;
      for (const Mode &m : modes)
        {
          number_weights.push_back(m.area_share /
                                   (m.mean * m.mean + m.sd * m.sd));
          sum += number_weights.back();
        }
      AssertThrow(sum > 0,
                  dealii::ExcMessage(name +
                                     ": the shares of the size modes are "
                                     "all zero."));
      for (double &w : number_weights)
        w /= sum;

      // Moments of the truncated mixture by quadrature, and the fraction
      // of samples the truncation accepts.
      const unsigned int n_points = 4000;
      const double       dx       = (upper - lower) / n_points;
      double             m0 = 0, m1 = 0, m2 = 0;
      for (unsigned int k = 0; k < n_points; ++k)
        {
          const double x = lower + (k + 0.5) * dx;
          double       p = 0;
          for (unsigned int i = 0; i < modes.size(); ++i)
            if (modes[i].sd > 0)
              p += number_weights[i] *
                   normal_density(x, modes[i].mean, modes[i].sd);
          m0 += p * dx;
          m1 += p * x * dx;
          m2 += p * x * x * dx;
        }
      // Modes without spread contribute a point mass.
      for (unsigned int i = 0; i < modes.size(); ++i)
        if (modes[i].sd == 0 && modes[i].mean >= lower &&
            modes[i].mean <= upper)
          {
            m0 += number_weights[i];
            m1 += number_weights[i] * modes[i].mean;
            m2 += number_weights[i] * modes[i].mean * modes[i].mean;
          }
      AssertThrow(m0 > 0.05,
                  dealii::ExcMessage(
                    name + ": only " + std::to_string(100 * m0) +
                    " % of the requested size distribution lies between the "
                    "minimum diameter " +
                    micrometres(lower) + " and the largest allowed diameter " +
                    micrometres(upper) +
                    "; choose a mean diameter inside that range."));
      truncated_mean = m1 / m0;
      truncated_sd =
        std::sqrt(std::max(0.0, m2 / m0 - truncated_mean * truncated_mean));
    }

    double
    SizeDistribution::sample(RandomSource &random) const
    {
      for (;;)
        {
          double       u    = random.uniform();
          unsigned int mode = 0;
          while (mode + 1 < modes.size() && u >= number_weights[mode])
            {
              u -= number_weights[mode];
              ++mode;
            }
          const double d = random.normal(modes[mode].mean, modes[mode].sd);
          if (d >= lower && d <= upper)
            return d;
        }
    }

    std::vector<double>
    SizeDistribution::sample_area(RandomSource &random, const double area) const
    {
      std::vector<double> diameters;
      double              total = 0;
      for (;;)
        {
          const double d = sample(random);
          const double a = M_PI * d * d / 4;
          if (total + a > area)
            {
              if (total + a - area < area - total)
                diameters.push_back(d);
              return diameters;
            }
          diameters.push_back(d);
          total += a;
        }
    }
  } // namespace Microstructure
} // namespace pbx
