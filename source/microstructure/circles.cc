#include <pbx/microstructure/circles.h>

#include <deal.II/base/utilities.h>

#include <cmath>
#include <numeric>
#include <sstream>

namespace pbx
{
  namespace Microstructure
  {
    Circles::Circles(dealii::ParameterHandler &prm, const double side_length)
      : circles(parse(prm.get("Grains")))
      , side_length(side_length)
      , wrap_x(prm.get_bool("Wrap in x"))
    {
      check();
    }

    Circles::Circles(const std::vector<Circle> &circles,
                     const double               side_length,
                     const bool                 wrap_x)
      : circles(circles)
      , side_length(side_length)
      , wrap_x(wrap_x)
    {
      check();
    }

    void
    Circles::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Grains",
        "",
        dealii::Patterns::Anything(),
        "Circular grains as 'x, y, radius' triples separated by ';'. "
        "Units: m. Centres must lie inside the square; radii must be "
        "positive and smaller than the side length.");
      prm.declare_entry(
        "Wrap in x",
        "false",
        dealii::Patterns::Bool(),
        "Whether a grain crossing x = 0 or x = L continues on the other "
        "side (use with confined, periodic sides).");
    }

    std::vector<Circle>
    Circles::parse(const std::string &text)
    {
      std::vector<Circle> result;
      for (const std::string &item :
           dealii::Utilities::split_string_list(text, ';'))
        {
          if (item.empty())
            continue;
          const auto values = dealii::Utilities::split_string_list(item, ',');
          AssertThrow(values.size() == 3,
                      dealii::ExcMessage(
                        "Microstructure/circles/Grains: <" + item +
                        "> is not an 'x, y, radius' triple (m)."));
          double v[3];
          for (unsigned int i = 0; i < 3; ++i)
            {
              try
                {
                  v[i] = dealii::Utilities::string_to_double(values[i]);
                }
              catch (...)
                {
                  AssertThrow(false,
                              dealii::ExcMessage(
                                "Microstructure/circles/Grains: <" + values[i] +
                                "> in <" + item + "> is not a number."));
                }
            }
          result.push_back({v[0], v[1], v[2]});
        }
      return result;
    }

    void
    Circles::check() const
    {
      for (const Circle &c : circles)
        {
          std::ostringstream s;
          s << "(" << c.x << ", " << c.y << ", " << c.radius << ")";
          AssertThrow(c.radius > 0 && c.radius < side_length,
                      dealii::ExcMessage(
                        "Microstructure/circles/Grains: grain " + s.str() +
                        " needs a radius between 0 and the side length."));
          AssertThrow(c.x >= 0 && c.x <= side_length && c.y >= 0 &&
                        c.y <= side_length,
                      dealii::ExcMessage(
                        "Microstructure/circles/Grains: grain " + s.str() +
                        " has its centre outside the square [0, " +
                        std::to_string(side_length) + "]^2 (m)."));
        }
    }

    std::string
    Circles::description() const
    {
      return std::to_string(circles.size()) + " circular grains";
    }

    int
    Circles::grain_at(const double x, const double y) const
    {
      for (unsigned int i = 0; i < circles.size(); ++i)
        {
          double dx = x - circles[i].x;
          if (wrap_x)
            dx -= side_length * std::round(dx / side_length);
          const double dy = y - circles[i].y;
          if (dx * dx + dy * dy <= circles[i].radius * circles[i].radius)
            return static_cast<int>(i);
        }
      return -1;
    }

    Phase
    Circles::phase_at(const double x, const double y) const
    {
      return grain_at(x, y) >= 0 ? grain : binder;
    }

    Request
    Circles::request() const
    {
      Request r;
      if (circles.empty())
        {
          r.volume_fraction = 0;
          return r;
        }
      double area = 0, sum = 0, sum2 = 0;
      for (const Circle &c : circles)
        {
          area += M_PI * c.radius * c.radius;
          sum += 2 * c.radius;
          sum2 += 4 * c.radius * c.radius;
        }
      const double n    = circles.size();
      r.volume_fraction = area / (side_length * side_length);
      r.diameter_mean   = sum / n;
      r.diameter_sd     = std::sqrt(std::max(0., sum2 / n - sum * sum / n / n));
      return r;
    }

    PBX_REGISTER_MICROSTRUCTURE(Circles,
                                "circles",
                                "circular grains listed by centre and radius")
  } // namespace Microstructure
} // namespace pbx
