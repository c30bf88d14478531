// The cracks: the failed faces as line cells, cracks_NNNN.pvtu and
// cracks.pvd, with every field output.

#include <pbx/postprocess/postprocessor.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace pbx
{
  namespace Postprocess
  {
    namespace
    {
      class Cracks : public Postprocessor
      {
      public:
        void
        fields(const Solver::Simulation &simulation,
               const unsigned int        cycle) override
        {
          // Failed faces as line cells in the current configuration
          // (mid-surface of the two sides), with their interface type. One
          // ASCII VTU piece per process and a PVTU record.
          const Mesh::FlatMesh &mesh   = simulation.flat_mesh();
          const MPI_Comm        comm   = simulation.get_mpi_communicator();
          const std::string    &folder = simulation.get_output_directory();
          const double         *u      = simulation.get_displacement().begin();
          const unsigned int    rank =
            dealii::Utilities::MPI::this_mpi_process(comm);
          const unsigned int ranks =
            dealii::Utilities::MPI::n_mpi_processes(comm);
          std::vector<unsigned int> failed;
          for (unsigned int k = 0; k < mesh.n_faces; ++k)
            if (simulation.get_cohesive_forces().face_failed(k))
              failed.push_back(k);
          const std::string stem =
            "cracks_" + dealii::Utilities::int_to_string(cycle, 4);
          {
            std::ofstream out(folder + "/" + stem + "." +
                              dealii::Utilities::int_to_string(rank, 4) +
                              ".vtu");
            out << "<?xml version=\"1.0\"?>\n"
                << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
                << "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
                << 2 * failed.size() << "\" NumberOfCells=\"" << failed.size()
                << "\">\n<Points>\n<DataArray type=\"Float64\" "
                   "NumberOfComponents=\"3\" format=\"ascii\">\n";
            out << std::setprecision(9);
            for (const unsigned int k : failed)
              for (unsigned int pair = 0; pair < 2; ++pair)
                {
                  const unsigned int *e = &mesh.face_dofs[8 * k + 4 * pair];
                  out << mesh.face_vertices[4 * k + 2 * pair] +
                           0.5 * (u[e[0]] + u[e[2]])
                      << ' '
                      << mesh.face_vertices[4 * k + 2 * pair + 1] +
                           0.5 * (u[e[1]] + u[e[3]])
                      << " 0\n";
                }
            out << "</DataArray>\n</Points>\n<Cells>\n"
                << "<DataArray type=\"Int32\" Name=\"connectivity\" "
                   "format=\"ascii\">\n";
            for (unsigned int i = 0; i < failed.size(); ++i)
              out << 2 * i << ' ' << 2 * i + 1 << '\n';
            out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" "
                   "format=\"ascii\">\n";
            for (unsigned int i = 0; i < failed.size(); ++i)
              out << 2 * (i + 1) << '\n';
            out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
                   "format=\"ascii\">\n";
            for (unsigned int i = 0; i < failed.size(); ++i)
              out << "3\n";
            out
              << "</DataArray>\n</Cells>\n<CellData Scalars=\"type\">\n"
              << "<DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n";
            for (const unsigned int k : failed)
              out << int(mesh.face_type[k]) << '\n';
            out << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n"
                << "</VTKFile>\n";
          }
          std::ostringstream pvd; // process 0
          if (rank == 0)
            {
              std::ofstream out(folder + "/" + stem + ".pvtu");
              out << "<?xml version=\"1.0\"?>\n"
                  << "<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\">\n"
                  << "<PUnstructuredGrid GhostLevel=\"0\">\n"
                  << "<PPoints><PDataArray type=\"Float64\" "
                     "NumberOfComponents=\"3\"/></PPoints>\n"
                  << "<PCellData Scalars=\"type\"><PDataArray type=\"Int32\" "
                     "Name=\"type\"/></PCellData>\n";
              for (unsigned int r = 0; r < ranks; ++r)
                out << "<Piece Source=\"" << stem << "."
                    << dealii::Utilities::int_to_string(r, 4) << ".vtu\"/>\n";
              out << "</PUnstructuredGrid>\n</VTKFile>\n";
              records.emplace_back(simulation.time(), stem + ".pvtu");
              dealii::DataOutBase::write_pvd_record(pvd, records);
            }
          write_on_root(comm, folder + "/cracks.pvd", pvd.str());
        }

        void
        save(const Solver::Simulation &,
             Checkpoint::Writer &writer) const override
        {
          writer.put(records);
        }

        void
        load(const Solver::Simulation &, Checkpoint::Reader &reader) override
        {
          reader.get(records);
        }

      private:
        std::vector<std::pair<double, std::string>> records; // process 0
      };
    } // namespace

    PBX_REGISTER_POSTPROCESSOR(
      Cracks,
      "cracks",
      "cracks_NNNN.pvtu and cracks.pvd with every field output: the failed "
      "faces as line cells in the current configuration, with their "
      "interface type (0 grain, 1 matrix, 2 interface)")
  } // namespace Postprocess
} // namespace pbx
