#ifndef pbx_microstructure_box_index_h
#define pbx_microstructure_box_index_h

#include <memory>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    /** An axis-aligned box [x_min, x_max] x [y_min, y_max] (m). */
    struct Box
    {
      double x_min, y_min, x_max, y_max;
    };

    /**
     * Spatial index of numbered axis-aligned boxes (a Boost.Geometry R-tree
     * behind a small interface, so that only one translation unit pays for
     * the Boost.Geometry headers). Used for neighbour searches of grains.
     */
    class BoxIndex
    {
    public:
      BoxIndex();
      ~BoxIndex();
      BoxIndex(BoxIndex &&) noexcept;
      BoxIndex &
      operator=(BoxIndex &&) noexcept;

      /** Replace the contents by @p boxes, box i carrying the number i. */
      void
      build(const std::vector<Box> &boxes);

      /** Add one box with number @p id. */
      void
      insert(const Box &box, const unsigned int id);

      /** Remove everything. */
      void
      clear();

      /**
       * Append to @p result the numbers of all boxes that intersect
       * @p query (touching counts).
       */
      void
      query(const Box &query, std::vector<unsigned int> &result) const;

      /** Number of boxes stored. */
      std::size_t
      size() const;

    private:
      struct Implementation;
      std::unique_ptr<Implementation> implementation;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
