#!/bin/sh
# The distributed set-up in groups (Geometry/Set-up group size): a scene
# with failing faces, confined (periodic pairs across the partitions), run
# on 1 process, on 3 in groups of 2 (two serial meshes, one on rank 0 for
# ranks 0-1 and one on rank 2) and on 4 in one group (rank 0 builds the
# mesh for all), oversubscribed on a small machine. The history and the
# energies agree with the run on 1 process to round-off, and on 4
# processes the group size changes nothing at all (the same partition).
#   mpi_groups.sh PBX_CFEM WORK_FOLDER
set -e
exe=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
cd "$work"
export OMPI_MCA_rmaps_base_oversubscribe=1
scene() {
  cat <<END
subsection Geometry
  set Side length = 0.6e-3
  set Element size = 30e-6
  set Set-up group size = $2
end
subsection Microstructure
  set Type = circles
  subsection circles
    set Wrap in x = true
    set Grains = 0.05e-3, 0.3e-3, 0.16e-3; 0.4e-3, 0.3e-3, 0.15e-3
  end
end
subsection Loading
  set Impact velocity = 200
  set Ramp time       = 5e-8
end
subsection Time
  set End time = 2.5e-7
end
subsection Output
  set Directory        = $1
  set History interval = 1e-8
  set Field interval   = 0
end
END
}
scene np1 1 > np1.prm
scene np3 2 > np3.prm
scene np4 0 > np4.prm
scene np4_each 1 > np4_each.prm
"$exe" np1.prm > np1.log 2>&1
mpirun --bind-to none -np 3 "$exe" np3.prm > np3.log 2>&1
mpirun --bind-to none -np 4 "$exe" np4.prm > np4.log 2>&1
mpirun --bind-to none -np 4 "$exe" np4_each.prm > np4_each.log 2>&1
failed=$(sed -n 's/^failed_faces_\(.*\): \(.*\)/\1 \2/p' np1/summary.txt | tr '\n' ' ')
echo "failed faces on 1 process: $failed"
for run in np3 np4; do
  for f in stress_strain.csv energy.csv; do
    # relative 1e-9, or absolute 1e-9 (MPa-sized stresses in Pa, J/m)
    numdiff -q -s ' \t\n,' -r 1e-9 -a 1e-9 np1/$f $run/$f > /dev/null ||
      { echo "$run/$f differs from the run on 1 process"; \
        numdiff -s ' \t\n,' -r 1e-9 -a 1e-9 np1/$f $run/$f | head -20; exit 1; }
  done
  grep '^failed_faces' np1/summary.txt > a.txt
  grep '^failed_faces' $run/summary.txt > b.txt
  cmp -s a.txt b.txt || { echo "$run: failed faces differ"; exit 1; }
  echo "$run: history, energies and failed faces as on 1 process"
done
for f in stress_strain.csv energy.csv temperature_histogram.csv; do
  cmp -s np4/$f np4_each/$f ||
    { echo "4 processes: $f depends on the set-up group size"; exit 1; }
done
echo "4 processes, one group or one serial mesh per process: the same to the last bit"
