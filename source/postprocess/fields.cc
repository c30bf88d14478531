// The fields, every Output/Field interval: solution_NNNN.pvtu (with one .vtu
// per process) and solution.pvd, or with Output/Format = hdf5 one
// solution_NNNN.h5 for all processes and solution.xdmf.

#include <pbx/postprocess/postprocessor.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/numerics/data_out.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pbx
{
  namespace Postprocess
  {
    namespace
    {
      class Fields : public Postprocessor
      {
      public:
        static void
        declare_parameters(dealii::ParameterHandler &prm)
        {
          prm.declare_entry(
            "Format",
            "vtu",
            dealii::Patterns::Selection("vtu|hdf5"),
            "Format of the field output. vtu: one .vtu file per process "
            "and output, a .pvtu record and solution.pvd; hdf5: one "
            "solution_NNNN.h5 file per output for all processes (written "
            "in parallel) and solution.xdmf, which ParaView opens (for "
            "large runs). The cracks are VTU either way.");
        }

        void
        parse_parameters(dealii::ParameterHandler &prm) override
        {
          hdf5 = prm.get("Format") == "hdf5";
#ifndef DEAL_II_WITH_HDF5
          AssertThrow(!hdf5,
                      dealii::ExcMessage(
                        "Output/Format = hdf5: this deal.II is built "
                        "without HDF5; use vtu."));
#endif
        }

        void
        fields(const Solver::Simulation &simulation,
               const unsigned int        cycle) override
        {
          const Mesh::FlatMesh &mesh  = simulation.flat_mesh();
          const auto           &bulk  = simulation.get_bulk_forces();
          const auto           &faces = simulation.get_cohesive_forces();
          const unsigned int    n_active =
            simulation.triangulation().n_active_cells();
          dealii::Vector<float> phase(n_active), von_mises(n_active),
            sxx(n_active), syy(n_active), sxy(n_active), damage(n_active),
            temperature(n_active), viscous(n_active);
          for (unsigned int c = 0; c < mesh.n_cells; ++c)
            {
              const unsigned int i       = mesh.cell_active_index[c];
              const auto [s00, s11, s01] = bulk.cauchy_stress(c);
              sxx[i]                     = s00;
              syy[i]                     = s11;
              sxy[i]                     = s01;
              von_mises[i] =
                std::sqrt(s00 * s00 - s00 * s11 + s11 * s11 + 3 * s01 * s01);
              phase[i]       = (c >= mesh.phase_begin[1]) ? 1 : 0;
              temperature[i] = bulk.temperatures()[c];
              viscous[i]     = bulk.cumulative_dissipation()[c];
            }
          for (unsigned int k = 0; k < mesh.n_faces; ++k)
            {
              const double d =
                faces.damage(mesh, simulation.cohesive_laws(), k);
              for (unsigned int s = 0; s < 2; ++s)
                if (mesh.face_cells[2 * k + s] >= 0)
                  {
                    const unsigned int i =
                      mesh.cell_active_index[mesh.face_cells[2 * k + s]];
                    damage[i] = std::max<float>(damage[i], d);
                  }
            }

          dealii::DataOut<2> data_out;
          data_out.attach_dof_handler(simulation.get_dof_handler());
          const std::vector<
            dealii::DataComponentInterpretation::DataComponentInterpretation>
            vector_interpretation(
              2,
              dealii::DataComponentInterpretation::component_is_part_of_vector);
          data_out.add_data_vector(simulation.get_displacement(),
                                   std::vector<std::string>(2, "displacement"),
                                   dealii::DataOut<2>::type_dof_data,
                                   vector_interpretation);
          data_out.add_data_vector(simulation.get_velocity(),
                                   std::vector<std::string>(2, "velocity"),
                                   dealii::DataOut<2>::type_dof_data,
                                   vector_interpretation);
          data_out.add_data_vector(phase, "phase");
          if (const auto *heat = simulation.get_heat())
            heat->add_to_data_out(data_out);
          else
            data_out.add_data_vector(temperature, "temperature");
          data_out.add_data_vector(sxx, "stress_xx");
          data_out.add_data_vector(syy, "stress_yy");
          data_out.add_data_vector(sxy, "stress_xy");
          data_out.add_data_vector(von_mises, "von_mises");
          data_out.add_data_vector(damage, "damage");
          data_out.add_data_vector(viscous, "viscous_dissipation_density");
          data_out.build_patches();
          const MPI_Comm     comm   = simulation.get_mpi_communicator();
          const std::string &folder = simulation.get_output_directory();
          if (hdf5)
            {
              // DG: the duplicate vertices must stay, or the jumps at the
              // cracks are merged away.
              dealii::DataOutBase::DataOutFilter filter(
                dealii::DataOutBase::DataOutFilterFlags(false, true));
              data_out.write_filtered_data(filter);
              const std::string name =
                "solution_" + dealii::Utilities::int_to_string(cycle, 4) +
                ".h5";
              data_out.write_hdf5_parallel(filter, folder + "/" + name, comm);
              xdmf_entries.push_back(
                data_out
                  .create_xdmf_entry(filter, name, simulation.time(), comm)
                  .get_xdmf_content(3, dealii::ReferenceCells::Triangle));
              // The XDMF record (as DataOut::write_xdmf_file() writes it),
              // written whole and renamed, a failure thrown everywhere.
              std::ostringstream xdmf;
              xdmf << "<?xml version=\"1.0\" ?>\n"
                   << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
                   << "<Xdmf Version=\"2.0\">\n  <Domain>\n"
                   << "    <Grid Name=\"CellTime\" GridType=\"Collection\" "
                      "CollectionType=\"Temporal\">\n";
              for (const auto &entry : xdmf_entries)
                xdmf << entry;
              xdmf << "    </Grid>\n  </Domain>\n</Xdmf>\n";
              write_on_root(comm, folder + "/solution.xdmf", xdmf.str());
              return;
            }
          const dealii::DataOutBase::VtkFlags flags(
            simulation.time(),
            cycle,
            true,
            dealii::DataOutBase::VtkFlags::best_speed);
          data_out.set_flags(flags);
          const std::string name =
            data_out.write_vtu_with_pvtu_record(folder + "/",
                                                "solution",
                                                cycle,
                                                comm,
                                                4);
          records.emplace_back(simulation.time(), name);
          std::ostringstream pvd;
          if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
            dealii::DataOutBase::write_pvd_record(pvd, records);
          write_on_root(comm, folder + "/solution.pvd", pvd.str());
        }

        void
        save(const Solver::Simulation &,
             Checkpoint::Writer &writer) const override
        {
          writer.put(records);
          writer.put(xdmf_entries);
        }

        void
        load(const Solver::Simulation &, Checkpoint::Reader &reader) override
        {
          reader.get(records);
          reader.get(xdmf_entries);
        }

      private:
        bool                                        hdf5 = false;
        std::vector<std::pair<double, std::string>> records;
        /** The XDMF grids of the outputs so far (with hdf5). */
        std::vector<std::string> xdmf_entries;
      };
    } // namespace

    PBX_REGISTER_POSTPROCESSOR(
      Fields,
      "fields",
      "the fields for ParaView, every Output/Field interval (solution.pvd, or "
      "solution.xdmf with Output/Format = hdf5): displacement, velocity, phase, temperature, Cauchy stress "
      "(xx, yy, xy, von Mises), cohesive damage and viscous dissipation")
  } // namespace Postprocess
} // namespace pbx
