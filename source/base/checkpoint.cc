#include <pbx/base/checkpoint.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#ifdef DEAL_II_WITH_HDF5
#  include <hdf5.h>
#endif

#include <cstdint>
#include <filesystem>

namespace pbx
{
  namespace Checkpoint
  {
    namespace
    {
      /** FNV-1a of @p bytes: catches a file changed or cut after it was
       * written (the HDF5 wrappers check their calls in debug builds
       * only). */
      std::uint64_t
      hash_of(const std::vector<char> &bytes)
      {
        std::uint64_t h = 1469598103934665603ull;
        for (const char c : bytes)
          {
            h ^= static_cast<unsigned char>(c);
            h *= 1099511628211ull;
          }
        return h;
      }

      [[noreturn]] void
      refuse(const std::string &file, const std::string &what)
      {
        AssertThrow(false,
                    dealii::ExcMessage("Checkpoint <" + file + ">: " + what));
        throw; // not reached
      }
    } // namespace


    void
    Reader::part(const std::string &name)
    {
      if (started)
        {
          finish();
          ++current;
        }
      started  = true;
      position = 0;
      if (current >= parts.size() || parts[current].first != name)
        mismatch("the part <" + name + "> is missing, found <" +
                 (current < parts.size() ? parts[current].first : "") + ">");
    }

    void
    Reader::finish() const
    {
      if (started && position != parts[current].second.size())
        mismatch(std::to_string(parts[current].second.size() - position) +
                 " bytes left unread");
    }

    void
    Reader::mismatch(const std::string &what) const
    {
      const std::string name =
        started && current < parts.size() ? parts[current].first : "";
      AssertThrow(false,
                  dealii::ExcMessage(
                    "The checkpoint does not fit this run (part <" + name +
                    ">: " + what +
                    "). It was written by another version of the program or "
                    "for another scene."));
      throw; // not reached
    }

    void
    Reader::get_bytes(void *data, const std::size_t n)
    {
      if (!started)
        mismatch("read before part()");
      const std::vector<char> &bytes = parts[current].second;
      if (n > bytes.size() - position)
        mismatch("it ends early");
      if (n > 0)
        std::memcpy(data, bytes.data() + position, n);
      position += n;
    }

    std::size_t
    Reader::get_size(const std::size_t entry_size)
    {
      std::size_t n;
      get(n);
      if (!started || n > (parts[current].second.size() - position) /
                            std::max<std::size_t>(entry_size, 1))
        mismatch("a count of " + std::to_string(n) + " is more than is left");
      return n;
    }


    bool
    available()
    {
#ifdef DEAL_II_WITH_HDF5
      return true;
#else
      return false;
#endif
    }

    std::string
    first_problem(const std::string &local, const MPI_Comm comm)
    {
      const unsigned int first = dealii::Utilities::MPI::max(
        local.empty() ? 0u : dealii::Utilities::MPI::this_mpi_process(comm) + 1,
        comm);
      return first == 0 ?
               std::string() :
               dealii::Utilities::MPI::broadcast(comm, local, first - 1);
    }

#ifdef DEAL_II_WITH_HDF5
    namespace
    {
      using dealii::Utilities::MPI::broadcast;
      using dealii::Utilities::MPI::this_mpi_process;

      /**
       * The HDF5 C interface with every return checked, and its objects
       * closed by their destructors (the deal.II wrappers abort the program
       * when an exception passes an open file, and check their calls in
       * debug builds only). A failed call marks the session; the caller
       * goes on with the collective calls and asks first_problem() at the
       * end, so that every process fails alike. The library's own error
       * printing is off meanwhile.
       */
      class Session
      {
      public:
        Session()
        {
          H5Eget_auto2(H5E_DEFAULT, &saved_function, &saved_data);
          H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        }

        ~Session()
        {
          H5Eset_auto2(H5E_DEFAULT, saved_function, saved_data);
        }

        /** An object of the library, closed with @p close. */
        class Handle
        {
        public:
          Handle(const hid_t id, herr_t (*close)(hid_t))
            : id(id)
            , close(close)
          {}

          Handle(const Handle &) = delete;
          Handle &
          operator=(const Handle &) = delete;

          ~Handle()
          {
            if (id >= 0)
              close(id);
          }

          operator hid_t() const
          {
            return id;
          }

        private:
          hid_t id;
          herr_t (*close)(hid_t);
        };

        /** @p id (an object or a status), marking a failure if it is
         * one. */
        hid_t
        check(const hid_t id, const std::string &what)
        {
          if (id < 0 && problem.empty())
            problem = what;
          return id;
        }

        std::string problem;

      private:
        H5E_auto2_t saved_function = nullptr;
        void       *saved_data     = nullptr;
      };

      using Handle = Session::Handle;

      /** A file access list for MPI-IO on @p comm. */
      hid_t
      parallel_access(Session &session, const MPI_Comm comm)
      {
        const hid_t fapl =
          session.check(H5Pcreate(H5P_FILE_ACCESS), "file access list");
        session.check(H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL),
                      "MPI-IO access");
        return fapl;
      }

      /** A collective transfer list. */
      hid_t
      collective_transfer(Session &session)
      {
        const hid_t dxpl =
          session.check(H5Pcreate(H5P_DATASET_XFER), "transfer list");
        session.check(H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE),
                      "collective transfer");
        return dxpl;
      }

      template <typename T>
      hid_t
      native_type()
      {
        return std::is_same<T, double>::value ? H5T_NATIVE_DOUBLE :
                                                H5T_NATIVE_UINT;
      }

      template <typename T>
      void
      write_attribute(Session &session, hid_t file, const char *name, T value)
      {
        Handle space(session.check(H5Screate(H5S_SCALAR), "dataspace"),
                     H5Sclose);
        Handle attribute(session.check(H5Acreate2(file,
                                                  name,
                                                  native_type<T>(),
                                                  space,
                                                  H5P_DEFAULT,
                                                  H5P_DEFAULT),
                                       "attribute"),
                         H5Aclose);
        session.check(H5Awrite(attribute, native_type<T>(), &value),
                      std::string("attribute ") + name);
      }

      template <typename T>
      T
      read_attribute(Session &session, hid_t file, const char *name)
      {
        T      value = 0;
        Handle attribute(session.check(H5Aopen(file, name, H5P_DEFAULT),
                                       "an attribute is missing"),
                         H5Aclose);
        session.check(H5Aread(attribute, native_type<T>(), &value),
                      std::string("attribute ") + name);
        return value;
      }

      /**
       * Write (or with @p read, read) the @p count 32-bit words at
       * @p offset of the one-dimensional dataset @p dataset: collective,
       * each process its own selection (none when @p count is 0).
       */
      void
      transfer_words(Session      &session,
                     const hid_t   dataset,
                     const hsize_t offset,
                     const hsize_t count,
                     unsigned int *words,
                     const bool    read)
      {
        Handle file_space(session.check(H5Dget_space(dataset), "dataspace"),
                          H5Sclose);
        const hsize_t one = std::max<hsize_t>(count, 1);
        Handle memory_space(session.check(H5Screate_simple(1, &one, nullptr),
                                          "dataspace"),
                            H5Sclose);
        if (count == 0)
          {
            session.check(H5Sselect_none(file_space), "selection");
            session.check(H5Sselect_none(memory_space), "selection");
          }
        else
          session.check(H5Sselect_hyperslab(file_space,
                                            H5S_SELECT_SET,
                                            &offset,
                                            nullptr,
                                            &count,
                                            nullptr),
                        "selection");
        Handle        dxpl(collective_transfer(session), H5Pclose);
        unsigned int  dummy = 0;
        unsigned int *data  = count == 0 ? &dummy : words;
        if (read)
          session.check(H5Dread(dataset,
                                H5T_NATIVE_UINT,
                                memory_space,
                                file_space,
                                dxpl,
                                data),
                        "reading data");
        else
          session.check(H5Dwrite(dataset,
                                 H5T_NATIVE_UINT,
                                 memory_space,
                                 file_space,
                                 dxpl,
                                 data),
                        "writing data");
      }

      /** A one-dimensional dataset of @p n words. */
      hid_t
      create_words(Session &session, hid_t group, const char *name, hsize_t n)
      {
        Handle space(session.check(H5Screate_simple(1, &n, nullptr),
                                   "dataspace"),
                     H5Sclose);
        return session.check(H5Dcreate2(group,
                                        name,
                                        H5T_NATIVE_UINT,
                                        space,
                                        H5P_DEFAULT,
                                        H5P_DEFAULT,
                                        H5P_DEFAULT),
                             "creating a dataset");
      }

      /** The length of the one-dimensional dataset @p dataset (0 if it is
       * not one). */
      hsize_t
      length_of(Session &session, const hid_t dataset)
      {
        Handle  space(session.check(H5Dget_space(dataset), "dataspace"),
                     H5Sclose);
        hsize_t n = 0;
        if (space >= 0 && H5Sget_simple_extent_ndims(space) == 1)
          H5Sget_simple_extent_dims(space, &n, nullptr);
        return n;
      }

      /** The layout of one part in the file: per process its byte count and
       * the two halves of its hash; the bytes of all processes follow each
       * other as 32-bit words, each process's padded to whole words. */
      struct PartLayout
      {
        std::vector<unsigned int> index; // 3 per process
        std::vector<hsize_t>      first_word;
        hsize_t                   total_words = 0;

        explicit PartLayout(std::vector<unsigned int> index_)
          : index(std::move(index_))
        {
          const unsigned int n = index.size() / 3;
          first_word.resize(n + 1, 0);
          for (unsigned int p = 0; p < n; ++p)
            first_word[p + 1] = first_word[p] + (index[3 * p] + 3) / 4;
          total_words = std::max<hsize_t>(first_word[n], 1);
        }
      };

      /**
       * The bytes of part @p name of process @p process, checked against
       * the hash, or empty with session.problem set. Collective: every
       * process reads some process's part.
       */
      std::vector<char>
      read_part(Session           &session,
                const hid_t        file,
                const std::string &name,
                const unsigned int process,
                const unsigned int n_processes)
      {
        Handle group(session.check(H5Gopen2(file, name.c_str(), H5P_DEFAULT),
                                   "a part is missing"),
                     H5Gclose);
        Handle index_set(session.check(H5Dopen2(group, "index", H5P_DEFAULT),
                                       "an index is missing"),
                         H5Dclose);
        Handle data(session.check(H5Dopen2(group, "data", H5P_DEFAULT),
                                  "data are missing"),
                    H5Dclose);
        // The length first: a damaged count must not allocate.
        const bool index_fits =
          length_of(session, index_set) == 3 * hsize_t(n_processes);
        if (!index_fits)
          session.check(-1, "the index of part <" + name + "> is damaged");
        std::vector<unsigned int> index(index_fits ? 3 * n_processes : 0, 0u);
        transfer_words(session, index_set, 0, index.size(), index.data(), true);
        index.resize(3 * n_processes, 0u);
        const PartLayout layout(index);
        if (length_of(session, data) != layout.total_words)
          session.check(-1, "part <" + name + "> is damaged");
        const hsize_t first = layout.first_word[process];
        const hsize_t count =
          session.problem.empty() ? layout.first_word[process + 1] - first : 0;
        std::vector<unsigned int> words(count);
        transfer_words(session, data, first, count, words.data(), true);
        if (!session.problem.empty())
          return {};
        std::vector<char> bytes(layout.index[3 * process]);
        if (!bytes.empty())
          std::memcpy(bytes.data(), words.data(), bytes.size());
        const std::uint64_t h = hash_of(bytes);
        if (layout.index[3 * process + 1] != static_cast<unsigned int>(h) ||
            layout.index[3 * process + 2] != static_cast<unsigned int>(h >> 32))
          session.check(-1,
                        "part <" + name +
                          "> is damaged (its checksum differs)");
        return bytes;
      }

      /** Refuse unless process 0 finds an HDF5 file at @p file
       * (collective). */
      void
      check_readable(const std::string &file, const MPI_Comm comm)
      {
        std::string problem;
        if (this_mpi_process(comm) == 0)
          {
            Session session;
            if (!std::filesystem::is_regular_file(file))
              problem = "there is no such file";
            else if (H5Fis_hdf5(file.c_str()) <= 0)
              problem = "not an HDF5 file (cut short or overwritten?)";
          }
        problem = broadcast(comm, problem, 0);
        if (!problem.empty())
          refuse(file, problem);
      }

      /** Whether a process has failed so far (collective): after a file is
       * created or opened, so that no process goes on into collective calls
       * the others skip. */
      bool
      any_failed(const Session &session, const MPI_Comm comm)
      {
        return dealii::Utilities::MPI::logical_or(!session.problem.empty(),
                                                  comm);
      }

      /** Throw @p session's problem on every process if any has one. */
      void
      agree(const Session &session, const std::string &file, MPI_Comm comm)
      {
        const std::string problem = first_problem(session.problem, comm);
        if (!problem.empty())
          refuse(file, problem + " (damaged or cut short?)");
      }

      /** The root attributes and the parameters of @p file open as @p h5. */
      Info
      read_head(Session &session, const hid_t h5)
      {
        Info info;
        info.version = read_attribute<unsigned int>(session, h5, "version");
        info.n_processes =
          read_attribute<unsigned int>(session, h5, "n_processes");
        info.time = read_attribute<double>(session, h5, "time");
        info.step = read_attribute<unsigned int>(session, h5, "step");
        if (!session.problem.empty() || info.n_processes == 0 ||
            info.n_processes > (1u << 24))
          {
            session.check(-1, "its attributes are damaged");
            return info;
          }
        const std::vector<char> text =
          read_part(session, h5, "parameters", 0, info.n_processes);
        if (session.problem.empty())
          {
            Reader reader({{"parameters", text}});
            reader.part("parameters");
            reader.get(info.parameters);
            reader.finish();
          }
        return info;
      }
    } // namespace

    void
    write(const std::string &file,
          const Writer      &writer,
          const Info        &info,
          const MPI_Comm     comm)
    {
      const unsigned int rank = this_mpi_process(comm);
      const unsigned int n    = dealii::Utilities::MPI::n_mpi_processes(comm);
      // The parameters and the names of the parts (process 0's), then the
      // parts, which are the same on every process in the same order.
      std::vector<std::string> part_names;
      std::string              names;
      for (const auto &part : writer.get_parts())
        {
          part_names.push_back(part.first);
          names += part.first + '\n';
        }
      AssertThrow(broadcast(comm, names, 0) == names,
                  dealii::ExcInternalError());
      Writer head;
      head.part("parameters");
      if (rank == 0)
        head.put(info.parameters);
      head.part("parts");
      if (rank == 0)
        head.put(part_names);

      const std::string partial = file + ".tmp";
      Session           session;
      {
        Handle fapl(parallel_access(session, comm), H5Pclose);
        Handle h5(session.check(H5Fcreate(partial.c_str(),
                                          H5F_ACC_TRUNC,
                                          H5P_DEFAULT,
                                          fapl),
                                "cannot create the file"),
                  H5Fclose);
        if (!any_failed(session, comm))
          {
            write_attribute(session, h5, "version", info.version);
            write_attribute(session, h5, "n_processes", n);
            write_attribute(session, h5, "time", info.time);
            write_attribute(session, h5, "step", info.step);
            for (const Writer *w :
                 std::array<const Writer *, 2>{{&head, &writer}})
              for (const auto &[name, bytes] : w->get_parts())
                {
                  if (bytes.size() >= (1ull << 32))
                    session.check(-1,
                                  "a part is larger than 4 GB on one process");
                  const std::uint64_t               h    = hash_of(bytes);
                  const std::array<unsigned int, 3> mine = {
                    {static_cast<unsigned int>(bytes.size()),
                     static_cast<unsigned int>(h),
                     static_cast<unsigned int>(h >> 32)}};
                  std::vector<unsigned int> index(3 * n);
                  const int                 ierr = MPI_Allgather(mine.data(),
                                                 3,
                                                 MPI_UNSIGNED,
                                                 index.data(),
                                                 3,
                                                 MPI_UNSIGNED,
                                                 comm);
                  AssertThrowMPI(ierr);
                  const PartLayout layout(index);

                  Handle group(session.check(H5Gcreate2(h5,
                                                        name.c_str(),
                                                        H5P_DEFAULT,
                                                        H5P_DEFAULT,
                                                        H5P_DEFAULT),
                                             "creating a group"),
                               H5Gclose);
                  Handle index_set(create_words(session, group, "index", 3 * n),
                                   H5Dclose);
                  transfer_words(session,
                                 index_set,
                                 0,
                                 rank == 0 ? index.size() : 0,
                                 index.data(),
                                 false);
                  Handle data(
                    create_words(session, group, "data", layout.total_words),
                    H5Dclose);
                  std::vector<unsigned int> words((bytes.size() + 3) / 4, 0u);
                  if (!bytes.empty())
                    std::memcpy(words.data(), bytes.data(), bytes.size());
                  transfer_words(session,
                                 data,
                                 layout.first_word[rank],
                                 words.size(),
                                 words.data(),
                                 false);
                }
            session.check(H5Fflush(h5, H5F_SCOPE_GLOBAL), "flushing");
          }
      }
      std::string problem = first_problem(session.problem, comm);
      // Whole on disk before it replaces the previous one.
      if (problem.empty() && rank == 0)
        {
          std::error_code ec;
          std::filesystem::rename(partial, file, ec);
          if (ec)
            problem = "cannot rename <" + partial + ">: " + ec.message();
        }
      problem = broadcast(comm, problem, 0);
      if (!problem.empty())
        refuse(file, problem);
    }

    Info
    read_info(const std::string &file, const MPI_Comm comm)
    {
      check_readable(file, comm);
      Session session;
      Info    info;
      {
        Handle fapl(parallel_access(session, comm), H5Pclose);
        Handle h5(session.check(H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl),
                                "cannot open it"),
                  H5Fclose);
        if (!any_failed(session, comm))
          info = read_head(session, h5);
      }
      agree(session, file, comm);
      if (info.version != format_version)
        refuse(file,
               "format version " + std::to_string(info.version) +
                 ", this program reads version " +
                 std::to_string(format_version));
      return info;
    }

    Reader
    read(const std::string &file, const MPI_Comm comm)
    {
      const Info         info = read_info(file, comm);
      const unsigned int n    = dealii::Utilities::MPI::n_mpi_processes(comm);
      if (info.n_processes != n)
        refuse(file,
               "written by " + std::to_string(info.n_processes) +
                 (info.n_processes == 1 ? " process" : " processes") +
                 "; resume it on as many (mpirun -np " +
                 std::to_string(info.n_processes) +
                 "): the partition of the mesh depends on the number");
      const unsigned int rank = this_mpi_process(comm);
      Session            session;
      std::vector<std::pair<std::string, std::vector<char>>> parts;
      {
        Handle fapl(parallel_access(session, comm), H5Pclose);
        Handle h5(session.check(H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl),
                                "cannot open it"),
                  H5Fclose);
        if (!any_failed(session, comm))
          {
            // The names of the parts, in the order they were written.
            const std::vector<char> names_bytes =
              read_part(session, h5, "parts", 0, n);
            std::vector<std::string> part_names;
            if (session.problem.empty())
              {
                Reader names({{"parts", names_bytes}});
                names.part("parts");
                names.get(part_names);
                names.finish();
              }
            // Every process reads as many parts (collective calls).
            part_names = dealii::Utilities::MPI::broadcast(comm, part_names, 0);
            for (const std::string &name : part_names)
              parts.emplace_back(name, read_part(session, h5, name, rank, n));
          }
      }
      agree(session, file, comm);
      return Reader(std::move(parts));
    }
#else
    void
    write(const std::string &file, const Writer &, const Info &, const MPI_Comm)
    {
      refuse(file, "this deal.II is built without HDF5");
    }

    Info
    read_info(const std::string &file, const MPI_Comm)
    {
      refuse(file, "this deal.II is built without HDF5");
    }

    Reader
    read(const std::string &file, const MPI_Comm)
    {
      refuse(file, "this deal.II is built without HDF5");
    }
#endif
  } // namespace Checkpoint
} // namespace pbx
