#ifndef pbx_base_checkpoint_h
#define pbx_base_checkpoint_h

#include <mpi.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pbx
{
  /**
   * Checkpoints: the whole state of a run, so that it can go on later
   * exactly as if it had not stopped (doc/user_guide.md, checkpoints).
   *
   * Every part of the state (the step, the bulk, the faces, contact, heat,
   * the ledger, each postprocessor) writes its members into a named part of
   * a Writer, in a fixed order, and reads them back from a Reader in the
   * same order. The values are copied bit for bit, so a resumed run repeats
   * the arithmetic of an uninterrupted one. write() stores the parts of all
   * processes in one HDF5 file, written in parallel; read() gives each
   * process its own parts back.
   */
  namespace Checkpoint
  {
    /** What a checkpoint file says about itself (the attributes of its
     * root). */
    struct Info
    {
      unsigned int version     = 0;
      unsigned int n_processes = 0;
      double       time        = 0; //!< s
      unsigned int step        = 0;
      /** The parameters of the run, as ParameterHandler prints them. */
      std::string parameters;
    };

    /** The format version write() stores; read() refuses others. 2: the
     * cohesive faces keep each pair's last Delta_n and traction excess; 3:
     * and which faces failed as a whole when their sides turned over; 4:
     * the support planes keep how far the nodes they do not check are; 5:
     * the binder history in blocks of cells, value by value; 6: the history
     * rows keep the cells' area change; 7: the cohesive faces keep which
     * failed pairs contact released, contact the face of each pair; 8: the
     * faces watched for the holds across vertices before failure and the
     * damaged faces pending; 9: the time stepping keeps the length of its
     * last step (the kinetic energy of the scheme). */
    constexpr unsigned int format_version = 9;

    /** One process's state, in named parts, as bytes. */
    class Writer
    {
    public:
      /** Start the part @p name; the puts that follow go into it. Every
       * process starts the same parts in the same order. */
      void
      part(const std::string &name)
      {
        parts.emplace_back(name, std::vector<char>());
      }

      /** A value that can be copied as bytes (numbers, flat structs). */
      template <typename T>
      std::enable_if_t<std::is_trivially_copyable<T>::value>
      put(const T &value)
      {
        put_bytes(&value, sizeof(T));
      }

      template <typename A, typename B>
      void
      put(const std::pair<A, B> &value)
      {
        put(value.first);
        put(value.second);
      }

      template <typename T, std::size_t N>
      void
      put(const std::array<T, N> &values)
      {
        for (const T &value : values)
          put(value);
      }

      void
      put(const std::string &value)
      {
        put(value.size());
        put_bytes(value.data(), value.size());
      }

      template <typename T>
      void
      put(const std::vector<T> &values)
      {
        put(values.size());
        if constexpr (std::is_trivially_copyable<T>::value)
          put_bytes(values.data(), values.size() * sizeof(T));
        else
          for (const T &value : values)
            put(value);
      }

      /** A map, as its entries (the order of the buckets is not kept: the
       * code only looks entries up). */
      template <typename K, typename V>
      void
      put(const std::unordered_map<K, V> &map)
      {
        put(map.size());
        for (const auto &entry : map)
          {
            put(entry.first);
            put(entry.second);
          }
      }

      /** The local elements (owned, then ghost) of a distributed vector. */
      template <typename VectorType>
      void
      put_local_elements(const VectorType &vector)
      {
        const std::size_t n = vector.locally_owned_size() +
                              vector.get_partitioner()->n_ghost_indices();
        put(n);
        put_bytes(vector.begin(), n * sizeof(*vector.begin()));
      }

      const std::vector<std::pair<std::string, std::vector<char>>> &
      get_parts() const
      {
        return parts;
      }

    private:
      void
      put_bytes(const void *data, const std::size_t n)
      {
        if (parts.empty())
          throw std::logic_error("Checkpoint::Writer: put before part()");
        std::vector<char> &bytes = parts.back().second;
        const auto        *p     = static_cast<const char *>(data);
        bytes.insert(bytes.end(), p, p + n);
      }

      std::vector<std::pair<std::string, std::vector<char>>> parts;
    };

    /**
     * One process's state as read(): the parts in the order they were
     * written. A read that does not match what was written (another
     * version, another scene, another partition) throws with the part's
     * name.
     */
    class Reader
    {
    public:
      Reader() = default;

      explicit Reader(
        std::vector<std::pair<std::string, std::vector<char>>> parts)
        : parts(std::move(parts))
      {}

      /** Go to the part @p name, which must be the next one written, and
       * check that the previous one was read to its end. */
      void
      part(const std::string &name);

      /** Check that the current part was read to its end. */
      void
      finish() const;

      template <typename T>
      std::enable_if_t<std::is_trivially_copyable<T>::value>
      get(T &value)
      {
        get_bytes(&value, sizeof(T));
      }

      template <typename A, typename B>
      void
      get(std::pair<A, B> &value)
      {
        get(value.first);
        get(value.second);
      }

      template <typename T, std::size_t N>
      void
      get(std::array<T, N> &values)
      {
        for (T &value : values)
          get(value);
      }

      void
      get(std::string &value)
      {
        value.resize(get_size(1));
        get_bytes(value.data(), value.size());
      }

      template <typename T>
      void
      get(std::vector<T> &values)
      {
        const std::size_t n =
          get_size(std::is_trivially_copyable<T>::value ? sizeof(T) : 1);
        values.resize(n);
        if constexpr (std::is_trivially_copyable<T>::value)
          get_bytes(values.data(), n * sizeof(T));
        else
          for (T &value : values)
            get(value);
      }

      /** Into an array the set-up sized: the count must match. */
      template <typename T>
      void
      get_same_size(std::vector<T> &values)
      {
        static_assert(std::is_trivially_copyable<T>::value);
        std::size_t n;
        get(n);
        if (n != values.size())
          mismatch("an array of " + std::to_string(n) + " values, " +
                   std::to_string(values.size()) + " expected");
        get_bytes(values.data(), n * sizeof(T));
      }

      template <typename K, typename V>
      void
      get(std::unordered_map<K, V> &map)
      {
        const std::size_t n = get_size(1);
        map.clear();
        map.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
          {
            K key;
            get(key);
            get(map[key]);
          }
      }

      /** Into a vector of the layout the run set up: the number of local
       * elements must match. */
      template <typename VectorType>
      void
      get_local_elements(VectorType &vector)
      {
        std::size_t n;
        get(n);
        const std::size_t expected =
          vector.locally_owned_size() +
          vector.get_partitioner()->n_ghost_indices();
        if (n != expected)
          mismatch("a vector of " + std::to_string(n) + " local values, " +
                   std::to_string(expected) + " expected");
        get_bytes(vector.begin(), n * sizeof(*vector.begin()));
      }

      /** Throw: the checkpoint does not fit this run. */
      [[noreturn]] void
      mismatch(const std::string &what) const;

    private:
      void
      get_bytes(void *data, const std::size_t n);

      /** A count of entries of @p entry_size bytes each, checked against
       * what is left. */
      std::size_t
      get_size(const std::size_t entry_size);

      std::vector<std::pair<std::string, std::vector<char>>> parts;
      std::size_t                                            current  = 0;
      std::size_t                                            position = 0;
      bool                                                   started  = false;
    };

    /**
     * Write the parts of every process into @p file, collectively: one
     * group per part with the bytes of all processes ("data", as 32-bit
     * words) and each process's byte count ("sizes"), and @p info as
     * attributes. The file is written as file.tmp and renamed, so a run
     * killed while writing leaves the previous checkpoint whole. Throws
     * where deal.II has no HDF5.
     */
    void
    write(const std::string &file,
          const Writer      &writer,
          const Info        &info,
          const MPI_Comm     comm);

    /** The attributes of @p file (collective). */
    Info
    read_info(const std::string &file, const MPI_Comm comm);

    /** This process's parts of @p file (collective); refused unless it was
     * written by as many processes as @p comm has. */
    Reader
    read(const std::string &file, const MPI_Comm comm);

    /**
     * The problem @p local of the first process that has one, on every
     * process ("" when none has): so that a failure on one process is
     * thrown on all, and none waits for the others in a collective call.
     * Collective.
     */
    std::string
    first_problem(const std::string &local, const MPI_Comm comm);

    /** Whether this deal.II can write checkpoints (it has HDF5). */
    bool
    available();
  } // namespace Checkpoint
} // namespace pbx

#endif
