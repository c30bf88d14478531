#include <pbx/microstructure/box_index.h>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <iterator>
#include <utility>

namespace pbx
{
  namespace Microstructure
  {
    namespace
    {
      namespace bg  = boost::geometry;
      namespace bgi = boost::geometry::index;

      using BoostPoint = bg::model::point<double, 2, bg::cs::cartesian>;
      using BoostBox   = bg::model::box<BoostPoint>;
      using Value      = std::pair<BoostBox, unsigned int>;

      BoostBox
      to_boost(const Box &b)
      {
        return BoostBox(BoostPoint(b.x_min, b.y_min),
                        BoostPoint(b.x_max, b.y_max));
      }
    } // namespace

    struct BoxIndex::Implementation
    {
      bgi::rtree<Value, bgi::rstar<16>> tree;
    };

    BoxIndex::BoxIndex()
      : implementation(std::make_unique<Implementation>())
    {}

    BoxIndex::~BoxIndex() = default;

    BoxIndex::BoxIndex(BoxIndex &&) noexcept = default;

    BoxIndex &
    BoxIndex::operator=(BoxIndex &&) noexcept = default;

    void
    BoxIndex::build(const std::vector<Box> &boxes)
    {
      std::vector<Value> values;
      values.reserve(boxes.size());
      for (unsigned int i = 0; i < boxes.size(); ++i)
        values.emplace_back(to_boost(boxes[i]), i);
      // The range constructor uses bulk loading (packing), which gives a
      // better tree than inserting one by one.
      implementation->tree =
        bgi::rtree<Value, bgi::rstar<16>>(values.begin(), values.end());
    }

    void
    BoxIndex::insert(const Box &box, const unsigned int id)
    {
      implementation->tree.insert(Value(to_boost(box), id));
    }

    void
    BoxIndex::clear()
    {
      implementation->tree.clear();
    }

    void
    BoxIndex::query(const Box &query, std::vector<unsigned int> &result) const
    {
      const BoostBox q = to_boost(query);
      for (auto it = implementation->tree.qbegin(bgi::intersects(q));
           it != implementation->tree.qend();
           ++it)
        result.push_back(it->second);
    }

    std::size_t
    BoxIndex::size() const
    {
      return implementation->tree.size();
    }
  } // namespace Microstructure
} // namespace pbx
