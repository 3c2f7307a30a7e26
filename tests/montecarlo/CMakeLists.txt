# gnomon mc as a user meets it, read back with h5py: threads agree, run 0 is `gnomon run`,
# --mc-run reproduces a row, samples have the requested moments, a killed batch resumes, and
# two MPI ranks (when MPI was found) give the threaded result.
add_test(NAME montecarlo.cli
         COMMAND ${CMAKE_COMMAND} -E env GNOMON=$<TARGET_FILE:gnomon> "MPIRUN=${GNOMON_MPIRUN}"
                 /usr/bin/python3 -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_mc.py)
set_tests_properties(montecarlo.cli PROPERTIES TIMEOUT 300)

# DAVE-ML parameters and <uncertainty> sampling (test_mc_dml.py).
add_test(NAME montecarlo.cli_dml
         COMMAND ${CMAKE_COMMAND} -E env GNOMON=$<TARGET_FILE:gnomon>
                 "GNOMON_SOURCE=${CMAKE_SOURCE_DIR}"
                 /usr/bin/python3 -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_mc_dml.py)
set_tests_properties(montecarlo.cli_dml PROPERTIES TIMEOUT 300)

# List components, turbulence.seed = per_run, wind_table_scale, event times (test_mc_keys.py).
add_test(NAME montecarlo.cli_keys
         COMMAND ${CMAKE_COMMAND} -E env GNOMON=$<TARGET_FILE:gnomon>
                 "GNOMON_SOURCE=${CMAKE_SOURCE_DIR}"
                 /usr/bin/python3 -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_mc_keys.py)
set_tests_properties(montecarlo.cli_keys PROPERTIES TIMEOUT 300)
