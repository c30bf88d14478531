#!/bin/sh
# A run killed with SIGKILL goes on from its last checkpoint with
# pbx-cfem --resume, and the resumed history, energies and temperature
# histogram equal those of an uninterrupted run byte for byte.
#   checkpoint_kill.sh PBX_CFEM WORK_FOLDER
set -e
exe=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
cd "$work"
scene() {
  cat <<END
subsection Geometry
  set Side length = 0.6e-3
  set Element size = 20e-6
end
subsection Microstructure
  set Type = circles
  subsection circles
    set Grains = 0.2e-3, 0.2e-3, 0.15e-3; 0.42e-3, 0.4e-3, 0.12e-3
  end
end
subsection Loading
  set Lateral sides = unconfined
  set Impact velocity = 200
end
subsection Contact
  set Enabled = true
end
subsection Time
  set End time = 6e-7
end
subsection Output
  set Directory = $1
  set Checkpoint interval = 3e-8
  set Field interval = 0
end
END
}
scene full > full.prm
scene killed > killed.prm
"$exe" full.prm > full.log
"$exe" killed.prm > killed.log 2>&1 &
pid=$!
# The first checkpoint is 5 % into the run: kill the run as it appears.
i=0
while [ ! -f killed/checkpoint.h5 ]; do
  sleep 0.05
  i=$((i + 1))
  if [ $i -gt 2400 ]; then
    echo "no checkpoint after 120 s"
    kill -9 $pid
    exit 1
  fi
done
kill -9 $pid
status=0
wait $pid || status=$?
if [ -f killed/summary.txt ] || [ $status -ne 137 ]; then
  echo "the run was not killed before its end (exit status $status)"
  exit 1
fi
"$exe" --resume killed/ > resume.log
for f in stress_strain.csv energy.csv temperature_histogram.csv; do
  cmp full/$f killed/$f
done
grep -q "interrupted: no" killed/summary.txt
echo "killed with SIGKILL at $(sed -n 's/^Resuming at //p' resume.log)" \
  "resumed: identical to the uninterrupted run"
