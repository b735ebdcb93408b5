# Bad input, table-driven: each case exits with status 2, names the key (or the file) in its
# message, and creates no output directory. Then the warnings `lfb check` and `lfb run` give for
# a bed the liquid would carry away, and for liquid constants used outside their ground.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/dry.toml "[particles]\ncount = 20\n")
file(WRITE ${WORK}/unknown_section.toml "[colum]\ndiameter_m = 0.05\n")
file(WRITE ${WORK}/broken.toml "[particles\ncount = 20\n")
file(WRITE ${WORK}/no_file.toml "[particles]\ninitial = \"file\"\n")
# Two of three spheres of 8 mm 0.08 mm apart: they overlap by 0.99 of a diameter.
file(WRITE ${WORK}/overlap.csv
     "id,x,y,z,vx,vy,vz\n1,0,0,0.1,0,0,0\n3,0,0,0.2,0,0,0\n2,0.00008,0,0.1,0,0,0\n")
file(WRITE ${WORK}/dup_seeds.toml
     "[sweep]\nkey = \"liquid.superficial_velocity_m_s\"\nvalues = [0.1]\nseeds = [1, 1, 2]\n")
# A float seed out of the integers' range (the sweep reader once converted it, UB).
file(WRITE ${WORK}/float_seed.toml
     "[sweep]\nkey = \"liquid.superficial_velocity_m_s\"\nvalues = [0.1]\nseeds = [1, 2e23]\n")
file(WRITE ${WORK}/extra_value.toml
     "[sweep]\nkey = \"liquid.superficial_velocity_m_s\"\nvalues = [0.1]\n[sweep.extra_seeds]\n\"0.3\" = [4]\n")
file(WRITE ${WORK}/extra_again.toml
     "[sweep]\nkey = \"liquid.superficial_velocity_m_s\"\nvalues = [0.1]\n[sweep.extra_seeds]\n\"0.1\" = [2]\n")
set(two_keys "[sweep]\nkeys = [\"liquid.superficial_velocity_m_s\", \"contact.restitution\"]\n")
file(WRITE ${WORK}/key_and_keys.toml "${two_keys}key = \"contact.restitution\"\nvalues = [[0.1], [0.9]]\n")
file(WRITE ${WORK}/keys_flat_values.toml "${two_keys}values = [0.1, 0.9]\n")
file(WRITE ${WORK}/keys_twice.toml
     "[sweep]\nkeys = [\"contact.restitution\", \"contact.restitution\"]\nvalues = [[0.8], [0.9]]\n")
file(WRITE ${WORK}/zip_unequal.toml "${two_keys}values = [[0.1, 0.2], [0.9]]\ncombine = \"zip\"\n")
file(WRITE ${WORK}/combine_unknown.toml "${two_keys}values = [[0.1], [0.9]]\ncombine = \"all\"\n")
file(WRITE ${WORK}/keys_extra_seeds.toml
     "${two_keys}values = [[0.1], [0.9]]\n[sweep.extra_seeds]\n\"0.1\" = [4]\n")
# Sweep files, one fault each, after a valid one-key head.
set(one_key "[sweep]\nkey = \"liquid.superficial_velocity_m_s\"\n")
file(WRITE ${WORK}/seeds_scalar.toml "${one_key}values = [0.1]\nseeds = 3\n")
file(WRITE ${WORK}/seeds_negative.toml "${one_key}values = [0.1]\nseeds = [1, -2]\n")
file(WRITE ${WORK}/no_key.toml "[sweep]\nvalues = [0.1]\n")
file(WRITE ${WORK}/keys_empty.toml "[sweep]\nkeys = []\nvalues = []\n")
file(WRITE ${WORK}/keys_no_section.toml "[sweep]\nkeys = [\"seed\"]\nvalues = [[1]]\n")
file(WRITE ${WORK}/values_empty.toml "${one_key}values = []\n")
file(WRITE ${WORK}/values_arrays.toml "${one_key}values = [[0.1]]\n")
file(WRITE ${WORK}/keys_one_empty.toml "${two_keys}values = [[0.1], []]\n")
file(WRITE ${WORK}/extra_not_table.toml "${one_key}values = [0.1]\nextra_seeds = [4]\n")
file(WRITE ${WORK}/sweep_unknown.toml "${one_key}values = [0.1]\nseed = [1]\n")
file(WRITE ${WORK}/sweep_broken.toml "[sweep\n${one_key}values = [0.1]\n")
file(WRITE ${WORK}/values_repeated.toml "${one_key}values = [0.1, 0.2, 0.10]\n")
file(WRITE ${WORK}/zip_repeated.toml
     "${two_keys}values = [[0.1, 0.2, 0.1], [0.9, 0.8, 0.9]]\ncombine = \"zip\"\n")
# The first point is valid, the second is refused by the case reader: no run may start.
file(WRITE ${WORK}/sweep_bad_value.toml "${one_key}values = [0.1, -0.1]\n")
file(WRITE ${WORK}/sweep_unknown_key.toml
     "[sweep]\nkey = \"liquid.superficial_velocity\"\nvalues = [0.1]\n")
# Particle files, one fault each (the column: 0.04 m wide, 0.48 m tall).
set(csv_head "id,x,y,z,vx,vy,vz\n")
file(WRITE ${WORK}/empty.csv "")
file(WRITE ${WORK}/no_vz.csv "id,x,y,z,vx,vy\n1,0,0,0.1,0,0\n")
file(WRITE ${WORK}/short_row.csv "${csv_head}1,0,0,0.1,0,0\n")
file(WRITE ${WORK}/word.csv "${csv_head}1,0,0,abc,0,0,0\n")
file(WRITE ${WORK}/nan.csv "${csv_head}1,0,0,nan,0,0,0\n")
file(WRITE ${WORK}/fractional_id.csv "${csv_head}1.5,0,0,0.1,0,0,0\n")
file(WRITE ${WORK}/zero_diameter.csv "id,x,y,z,vx,vy,vz,diameter\n1,0,0,0.1,0,0,0,0\n")
file(WRITE ${WORK}/header_only.csv "${csv_head}")
file(WRITE ${WORK}/repeated_id.csv "${csv_head}1,0,0,0.1,0,0,0\n1,0,0,0.2,0,0,0\n")
# Positions in millimetres: z = 100 is 100 m, above the 0.48 m lid.
file(WRITE ${WORK}/millimetres.csv "${csv_head}1,0,0,100,0,0,0\n")
file(WRITE ${WORK}/wide_sphere.csv "id,x,y,z,vx,vy,vz,diameter\n1,0,0,0.1,0,0,0,1\n")
file(WRITE ${WORK}/into_wall.csv "${csv_head}1,0.0199,0,0.1,0,0,0\n")
file(WRITE ${WORK}/into_bottom.csv "${csv_head}1,0,0,0.001,0,0,0\n")
set(from_file "--set,particles.initial=\"file\",--set,particles.file=${WORK}")

# Each entry: name | what the message must contain | the arguments of `lfb run`, comma-separated
# (a ";" would split the entry: it is CMake's list separator).
set(cases
  "unknown key|contact.restitusion|--set,contact.restitusion=0.8"
  "wrong type|particles.count|--set,particles.count=\"many\""
  "negative size|particles.diameter_m|--set,particles.diameter_m=-0.008"
  "zero size|column.diameter_m|--set,column.diameter_m=0"
  "restitution above 1|contact.restitution|--set,contact.restitution=1.5"
  "restitution 0|contact.wall_restitution|--set,contact.wall_restitution=0"
  "more particles than fit|particles.count|--set,particles.count=100000"
  "particle wider than the column|particles.diameter_m|--set,particles.diameter_m=0.05"
  "cell under a diameter|liquid.cell_height_m|--set,liquid.cell_height_m=0.004"
  "time step over t_c/20|time.time_step_s|--set,time.time_step_s=1e-3"
  "unknown section|[colum]|${WORK}/unknown_section.toml"
  "unknown choice|liquid.voidage|--set,liquid.voidage=\"smooth\""
  "particles lighter than the liquid|particles.density_kg_m3|--set,particles.density_kg_m3=900"
  "a density in g/cm^3|2.5 g/cm^3 is 2500 kg/m^3|--set,particles.density_kg_m3=2.5"
  "a density above any solid's|particles.density_kg_m3|--set,particles.density_kg_m3=2.5e6"
  "terminal velocity 0 (auto is meant)|liquid.terminal_velocity_m_s|--set,liquid.terminal_velocity_m_s=0"
  "a word for u_mf other than auto|liquid.minimum_fluidization_velocity_m_s|--set,liquid.minimum_fluidization_velocity_m_s=\"wen_yu\""
  "auto where the closure has no free fall|liquid.terminal_velocity_m_s|--set,liquid.drag_closure=\"tang\",--set,liquid.terminal_velocity_m_s=\"auto\""
  "negative superficial velocity|liquid.superficial_velocity_m_s|--set,liquid.superficial_velocity_m_s=-0.1"
  "wet restitution without a liquid|contact.restitution_model|${WORK}/dry.toml,--set,contact.restitution_model=\"wet\""
  "lubrication without a liquid|contact.restitution_model|${WORK}/dry.toml,--set,contact.restitution_model=\"lubrication\""
  "lubrication with the Hertz law|contact.restitution_model|--set,contact.restitution_model=\"lubrication\",--set,contact.law=\"hertz_mindlin\""
  "lubrication with friction|contact.friction_coefficient|--set,contact.restitution_model=\"lubrication\",--set,contact.friction_coefficient=0.3"
  "lubrication inner cut-off above the outer|contact.lubrication_min_gap_m|--set,contact.restitution_model=\"lubrication\",--set,contact.lubrication_min_gap_m=0.01"
  "lubrication film reaching the axis|contact.lubrication_cutoff_ratio|--set,contact.restitution_model=\"lubrication\",--set,contact.lubrication_cutoff_ratio=5"
  "lubrication film too stiff for the step|time.time_step_s|--set,contact.restitution_model=\"lubrication\",--set,contact.lubrication_min_gap_m=1e-10"
  "no particle file|particles.file|${WORK}/no_file.toml"
  "overlapping particles in a file|particles 1 and 2 overlap by 0.99 of the smaller diameter (1 pair|--set,particles.initial=\"file\",--set,particles.file=${WORK}/overlap.csv"
  "particles of a file overlapping beyond the allowance|than particles.max_initial_overlap_fraction = 0.5|--set,particles.initial=\"file\",--set,particles.file=${WORK}/overlap.csv,--set,particles.max_initial_overlap_fraction=0.5"
  "a sphere of a file wider than the column|particles.file: ${WORK}/wide_sphere.csv: particle 1 of diameter 1 m does not fit|--set,particles.initial=\"file\",--set,particles.file=${WORK}/wide_sphere.csv"
  "a sphere of a file half into the wall|particle 1 reaches 0.488 of its diameter into the side wall|--set,particles.initial=\"file\",--set,particles.file=${WORK}/into_wall.csv"
  "a sphere of a file pressed through the bottom|particle 1 reaches 0.375 of its diameter into the bottom|--set,particles.initial=\"file\",--set,particles.file=${WORK}/into_bottom.csv"
  "initial overlap of a whole diameter|particles.max_initial_overlap_fraction|--set,particles.max_initial_overlap_fraction=1"
  "output interval under a step|output.interval_s|--set,output.interval_s=1e-7"
  "maximum duration under the duration|time.max_duration_s|--set,time.duration_s=2,--set,time.max_duration_s=1"
  "maximum duration of a run of none|time.max_duration_s|--set,time.duration_s=0,--set,time.max_duration_s=1"
  "particle kernel of zero width|liquid.voidage_sigma_m|--set,liquid.voidage=\"particle_kernel\",--set,liquid.voidage_sigma_m=0"
  "rings thinner than half a particle|liquid.voidage_rings|--set,liquid.voidage=\"ring_cells\",--set,liquid.voidage_rings=3"
  "a ring flux split without rings|liquid.ring_flux|--set,liquid.ring_flux=\"equal_pressure_gradient\""
  "a ring flux split of Eq. 11|liquid.ring_flux|--set,liquid.voidage=\"ring_cells\",--set,liquid.ring_flux=\"equal_pressure_gradient\",--set,liquid.mean_velocity=\"interstitial\""
  "an unknown ring flux|liquid.ring_flux|--set,liquid.ring_flux=\"uneven\""
  "a fluctuation held past the interval|liquid.fluctuation_update_steps|--set,liquid.fluctuation_update_steps=1001"
  "a fluctuation updated every 0 steps|liquid.fluctuation_update_steps|--set,liquid.fluctuation_update_steps=0"
  "a grid shifted by a whole cell|liquid.cell_shift_fraction|--set,liquid.cell_shift_fraction=1"
  "a shifted grid under the ring flux split|liquid.cell_shift_fraction|--set,liquid.cell_shift_fraction=0.5,--set,liquid.voidage=\"ring_cells\",--set,liquid.ring_flux=\"equal_pressure_gradient\""
  "mean pressure share without the drag over eps|liquid.pressure_share_slip|--set,liquid.pressure_share_slip=\"mean\",--set,liquid.formulation=\"pressure_gradient\""
  "mean pressure share with a held coefficient|liquid.pressure_share_slip|--set,liquid.pressure_share_slip=\"mean\",--set,liquid.drag_coefficient_update=\"interval\""
  "added mass unknown|liquid.added_mass|--set,liquid.added_mass=\"basset\""
  "broken TOML|broken.toml|${WORK}/broken.toml"
  "negative seed|seed|--set,seed=-3"
  "sample interval under a step|measure.sample_interval_s|--set,measure.sample_interval_s=1e-9"
  "over-damped contact, step too long|time.time_step_s|--set,contact.restitution=0.01,--set,contact.restitution_calibration=\"exact\",--set,time.time_step_s=9e-4"
  "a terminal velocity no drag reaches|liquid.terminal_velocity_m_s|--set,liquid.terminal_velocity_m_s=1e308"
  "duplicate seeds in a sweep|sweep.seeds|sweep,${WORK}/dup_seeds.toml"
  "a swept value twice|sweep.values: holds the point liquid.superficial_velocity_m_s = 0.10 twice|sweep,${WORK}/values_repeated.toml"
  "a zipped point twice|sweep.values: holds the point liquid.superficial_velocity_m_s = 0.1, contact.restitution = 0.9 twice|sweep,${WORK}/zip_repeated.toml"
  "a float seed out of range in a sweep|sweep.seeds|sweep,${WORK}/float_seed.toml"
  "extra seeds at a value the sweep lacks|sweep.extra_seeds.\"0.3\"|sweep,${WORK}/extra_value.toml"
  "an extra seed that every value has|sweep.extra_seeds.\"0.1\"|sweep,${WORK}/extra_again.toml"
  "sweep key and keys both|sweep.keys: give either key|sweep,${WORK}/key_and_keys.toml"
  "sweep keys with one array of values|sweep.values: must hold one array of values per key|sweep,${WORK}/keys_flat_values.toml"
  "a swept key twice|sweep.keys: names contact.restitution twice|sweep,${WORK}/keys_twice.toml"
  "a zip of unequal lengths|contact.restitution has 1, liquid.superficial_velocity_m_s has 2|sweep,${WORK}/zip_unequal.toml"
  "an unknown combine|sweep.combine|sweep,${WORK}/combine_unknown.toml"
  "extra seeds in a sweep of several keys|sweep.extra_seeds: applies to a sweep of one key|sweep,${WORK}/keys_extra_seeds.toml"
  # Every section's generic classes (wrong type, out of range, unknown key), then the cross-key
  # rules and the file contents the rows above do not reach (lfb issue 31, item 7).
  # Top level and --set.
  "a word for the seed|seed: must be an integer, got string|--set,seed=\"one\""
  "a fractional thread count|threads: must be an integer, got floating-point|--set,threads=1.5"
  "a negative thread count|threads: must be between 0 and 4096, got -1|--set,threads=-1"
  "an unknown top-level key|seeds: unknown key (did you mean 'seed'?)|--set,seeds=3"
  "a section given as a value|column: must be a table ([column])|--set,column=3"
  "--set without a value|--set seed: expected section.key=value|--set,seed"
  "--set into a value|--set contact.law.x: 'law' is not a table|--set,contact.law.x=1"
  "--set of a value neither TOML nor a word|--set contact.law: cannot read the value 'a\"b'|--set,contact.law=a\"b"
  "a case file that does not exist|missing.toml|${WORK}/missing.toml"
  # [column]
  "a word for the column's height|column.height_m: must be a number, got string|--set,column.height_m=\"tall\""
  "an unknown column key|column.diametre_m: unknown key (did you mean 'diameter_m'?)|--set,column.diametre_m=0.04"
  "a column lower than a particle|particles.diameter_m: a particle of 0.008 m does not fit under the lid at 0.007 m|--set,column.height_m=0.007"
  # [particles]
  "an array for the diameter|particles.diameter_m: must be a number, got array|--set,particles.diameter_m=[0.008]"
  "a float count|particles.count: must be an integer, got floating-point|--set,particles.count=201.0"
  "no particles|particles.count: must be between 1 and 100000000, got 0|--set,particles.count=0"
  "a negative count|particles.count: must be between 1 and 100000000, got -5|--set,particles.count=-5"
  "an empty initial state|particles.initial: must be one of 'random', 'file', got ''|--set,particles.initial=\"\""
  "a particle file with a random start|particles.file: is read only with initial = \"file\"|--set,particles.file=${WORK}/overlap.csv"
  "an unknown particles key|particles.colour: unknown key|--set,particles.colour=\"red\""
  "a misspelt auto|particles.max_initial_overlap_fraction: must be \"auto\" or a number, got 'atuo' (did you mean 'auto'?)|--set,particles.max_initial_overlap_fraction=\"atuo\""
  "insertion above the lid|particles.insertion_height_m: must not exceed column.height_m (0.48 m)|--set,particles.insertion_height_m=1"
  "a dry density in g/cm^3 (the time step names it)|or is particles.density_kg_m3 = 2.5 a density in g/cm^3? 2.5 g/cm^3 is 2500 kg/m^3|${WORK}/dry.toml,--set,particles.density_kg_m3=2.5"
  # Random insertion: 117 spheres fill 0.5 of a 5 cm column, past the 0.3 where addition jams.
  "random insertion jammed|particles.count: random insertion placed only|${WORK}/dry.toml,--set,column.height_m=0.05,--set,particles.count=117"
  "an insertion height of one diameter|particles.insertion_height_m: 0.008 m leaves no room for the centres|${WORK}/dry.toml,--set,particles.count=1,--set,particles.insertion_height_m=0.008"
  # [contact]
  "a word for the stiffness|contact.stiffness_n_m: must be a number, got string|--set,contact.stiffness_n_m=\"stiff\""
  "a NaN stiffness|contact.stiffness_n_m: must be finite|--set,contact.stiffness_n_m=nan"
  "an infinite Young's modulus|contact.young_modulus_pa: must be finite|--set,contact.young_modulus_pa=inf"
  "Poisson's ratio of 0.5|contact.poisson_ratio: must be > -1 and < 0.5, got 0.5|--set,contact.poisson_ratio=0.5"
  "a number for a switch|contact.repulsive_only: must be true or false, got integer|--set,contact.repulsive_only=1"
  "a number for a choice|contact.law: must be a string, got integer|--set,contact.law=3"
  "a law cut short|contact.law: must be one of 'linear_spring_dashpot', 'hertz_mindlin', got 'hertz' (did you mean 'hertz_mindlin'?)|--set,contact.law=\"hertz\""
  "the Hertz contact over the time step|time.time_step_s: 1e-05 s is over 1/20 of the contact time 2.04083e-05 s (contact.young_modulus_pa = 6e+10 Pa)|--set,contact.law=\"hertz_mindlin\""
  "the wet restitution's damping over the time step|time.time_step_s: 0.0001 s is too long for the wet restitution's strongest damping|--set,contact.restitution_model=\"wet\",--set,time.time_step_s=1e-4"
  "lubrication with wall friction|contact.wall_friction_coefficient: restitution_model = \"lubrication\" is frictionless|--set,contact.restitution_model=\"lubrication\",--set,contact.wall_friction_coefficient=0.3"
  # [liquid]
  "a word for the superficial velocity|liquid.superficial_velocity_m_s: must be a number, got string|--set,liquid.superficial_velocity_m_s=\"fast\""
  "a fractional ring count|liquid.voidage_rings: must be an integer, got floating-point|--set,liquid.voidage_rings=2.5"
  "a switch for v_t|liquid.terminal_velocity_m_s: must be \"auto\" or a number, got boolean|--set,liquid.terminal_velocity_m_s=true"
  "a word for the liquid's switch|liquid.enabled: must be true or false, got string|--set,liquid.enabled=\"no\""
  "an unknown liquid key|liquid.viscosity_pa: unknown key (did you mean 'viscosity_pa_s'?)|--set,liquid.viscosity_pa=1e-3"
  "a cell taller than the column|liquid.cell_height_m: is taller than the column|--set,liquid.cell_height_m=1"
  "no gravity under a liquid|gravity.acceleration_m_s2: must be > 0 with a liquid|--set,gravity.acceleration_m_s2=0"
  "the liquid updated within a step|liquid.update_interval_s: must be at least one time step (1e-05 s)|--set,liquid.update_interval_s=1e-6"
  # [gravity]
  "a string for g|gravity.acceleration_m_s2: must be a number, got string|--set,gravity.acceleration_m_s2=\"9.81\""
  "a negative g|gravity.acceleration_m_s2: must be >= 0, got -9.81|--set,gravity.acceleration_m_s2=-9.81"
  "an unknown gravity key|gravity.g: unknown key|--set,gravity.g=9.81"
  # [time]
  "a word for the time step|time.time_step_s: must be a number, got string|--set,time.time_step_s=\"small\""
  "a negative duration|time.duration_s: must be >= 0, got -1|--set,time.duration_s=-1"
  "an unknown time key|time.dt: unknown key|--set,time.dt=1e-5"
  # [output]
  "a word for a switch|output.collisions: must be true or false, got string|--set,output.collisions=\"yes\""
  "an output interval of 0|output.interval_s: must be > 0, got 0|--set,output.interval_s=0"
  "an unknown output key|output.vtk_interval: unknown key (did you mean 'vtk_interval_s'?)|--set,output.vtk_interval=0.1"
  "checkpoints within a step|output.checkpoint_interval_s: must be 0 (none) or at least one time step|--set,output.checkpoint_interval_s=1e-7"
  "VTK files within a step|output.vtk_interval_s: must be 0 (none) or at least one time step|--set,output.vtk_interval_s=1e-7"
  # [measure]
  "a word for the sample interval|measure.sample_interval_s: must be a number, got string|--set,measure.sample_interval_s=\"often\""
  "a negative impact cut-off|measure.impact_speed_cutoff_m_s: must be >= 0, got -1|--set,measure.impact_speed_cutoff_m_s=-1"
  "an unknown measure key|measure.g0: unknown key|--set,measure.g0=\"bagnold\""
  "a misspelt g0|measure.radial_distribution: must be one of 'bagnold', 'carnahan_starling', 'lun_savage', got 'bagnol' (did you mean 'bagnold'?)|--set,measure.radial_distribution=\"bagnol\""
  # The particle file's content.
  "a particle file that does not exist|particles.file: cannot open|${from_file}/missing.csv"
  "an empty particle file|particles.file: ${WORK}/empty.csv is empty|${from_file}/empty.csv"
  "a particle file without vz|no_vz.csv: the header has no column 'vz'|${from_file}/no_vz.csv"
  "a particle file's short row|short_row.csv:2: no value for 'vz'|${from_file}/short_row.csv"
  "a word in a particle file|word.csv:2: 'abc' in column 'z' is not a number|${from_file}/word.csv"
  "NaN in a particle file|nan.csv:2: 'nan' in column 'z' is not finite|${from_file}/nan.csv"
  "a fractional id in a particle file|fractional_id.csv:2: id must be an integer of at most 2^53|${from_file}/fractional_id.csv"
  "a diameter of 0 in a particle file|zero_diameter.csv:2: diameter must be > 0|${from_file}/zero_diameter.csv"
  "a particle file of a header only|header_only.csv holds no particles|${from_file}/header_only.csv"
  "a repeated id in a particle file|repeated_id.csv:3: id must be a unique integer|${from_file}/repeated_id.csv"
  "a particle file in millimetres|millimetres.csv: particle 1 lies outside the column|${from_file}/millimetres.csv"
  # [sweep]: its keys' types and ranges, and the sweep file's content.
  "a scalar of seeds in a sweep|sweep.seeds: must be a non-empty array of integers|sweep,${WORK}/seeds_scalar.toml"
  "a negative seed in a sweep|sweep.seeds: must hold non-negative integers|sweep,${WORK}/seeds_negative.toml"
  "a sweep without a key|sweep.key: must name the swept input key as \"section.key\"|sweep,${WORK}/no_key.toml"
  "a sweep of no keys|sweep.keys: must be a non-empty array of \"section.key\" names|sweep,${WORK}/keys_empty.toml"
  "a swept key without its section|sweep.keys: must hold swept input keys as \"section.key\"|sweep,${WORK}/keys_no_section.toml"
  "a sweep of no values|sweep.values: must be a non-empty array of values for liquid.superficial_velocity_m_s|sweep,${WORK}/values_empty.toml"
  "a sweep's values of arrays|sweep.values: holds plain values only|sweep,${WORK}/values_arrays.toml"
  "a swept key with no values|sweep.values[1]: must be a non-empty array of values for contact.restitution|sweep,${WORK}/keys_one_empty.toml"
  "extra seeds not a table|sweep.extra_seeds: must be a table of value = [seeds]|sweep,${WORK}/extra_not_table.toml"
  "an unknown sweep key|sweep.seed: unknown key|sweep,${WORK}/sweep_unknown.toml"
  "a broken sweep file|sweep_broken.toml: Error while parsing table header|sweep,${WORK}/sweep_broken.toml"
  "a sweep file without a sweep|dry.toml: [sweep]: a sweep file needs a [sweep] table|sweep,${WORK}/dry.toml"
  "a swept value the case refuses|sweep_bad_value.toml: liquid.superficial_velocity_m_s: must be >= 0, got -0.1|sweep,${WORK}/sweep_bad_value.toml"
  "a swept key the case lacks|liquid.superficial_velocity: unknown key (did you mean 'superficial_velocity_m_s'?)|sweep,${WORK}/sweep_unknown_key.toml"
  "a sweep file that does not exist|missing.toml|sweep,${WORK}/missing.toml")
set(i 0)
foreach(entry IN LISTS cases)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 key)
  list(SUBLIST parts 2 -1 args)
  string(REPLACE "," ";" args "${args}")
  math(EXPR i "${i} + 1")
  set(out ${WORK}/out_${i})
  # Each runs `lfb run ARGS`, or `lfb sweep FILE` when ARGS start with "sweep".
  set(command run)
  list(GET args 0 first)
  if(first STREQUAL "sweep")
    set(command sweep)
    list(REMOVE_AT args 0)
  endif()
  execute_process(COMMAND ${LFB} ${command} ${args} --out ${out} --quiet RESULT_VARIABLE rc
                  OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${name}: exit status ${rc}, expected 2\n${stderr}")
  endif()
  string(FIND "${stderr}" "${key}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${name}: the message does not name '${key}':\n${stderr}")
  endif()
  if(EXISTS ${out})
    message(FATAL_ERROR "${name}: the refused run created ${out}")
  endif()
  string(STRIP "${stderr}" stderr)
  message(STATUS "${name}: ${stderr}")
endforeach()
message(STATUS "${i} bad inputs refused with status 2, the key named, nothing created")

# Durations and intervals whose step counts do not fit: refused by `lfb check` (`lfb run` checks
# the same first; without the check it would step for ever). 1e300 s, and 1 s of 1e-300 s steps.
foreach(entry "time.duration_s|time.duration_s=1e300"
              "time.max_duration_s|time.max_duration_s=1e300"
              "output.interval_s|output.interval_s=1e300"
              "output.checkpoint_interval_s|output.checkpoint_interval_s=1e300"
              "output.vtk_interval_s|output.vtk_interval_s=1e300"
              "measure.sample_interval_s|measure.sample_interval_s=1e300"
              "liquid.update_interval_s|liquid.update_interval_s=1e300"
              "time.duration_s: 1 s is 1e+300 time steps|time.duration_s=1|time.time_step_s=1e-300")
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 key)
  list(SUBLIST parts 1 -1 assignments)
  set(assignment "")
  foreach(a IN LISTS assignments)
    list(APPEND assignment --set ${a})
  endforeach()
  execute_process(COMMAND ${LFB} check ${assignment} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  string(FIND "${stderr}" "${key}" at)
  if(NOT rc EQUAL 2 OR at EQUAL -1)
    message(FATAL_ERROR "${assignment}: lfb check exit ${rc}, expected 2 naming ${key}:\n${stderr}")
  endif()
  string(STRIP "${stderr}" stderr)
  message(STATUS "step count of ${assignment}: ${stderr}")
endforeach()

# A finished run is refused without --force (the directory exists, so only: nothing touched).
execute_process(COMMAND ${LFB} run ${WORK}/dry.toml --set time.duration_s=0.001 --out ${WORK}/done
                --quiet RESULT_VARIABLE rc)
file(TIMESTAMP ${WORK}/done/summary.json before)
execute_process(COMMAND ${LFB} run ${WORK}/dry.toml --out ${WORK}/done --quiet RESULT_VARIABLE rc
                ERROR_VARIABLE stderr)
file(TIMESTAMP ${WORK}/done/summary.json after)
if(NOT rc EQUAL 2 OR NOT stderr MATCHES "--force" OR NOT before STREQUAL after)
  message(FATAL_ERROR "a finished run was not refused untouched: ${rc} ${stderr}")
endif()

# A bed the liquid would carry away: warnings from `lfb check`, not errors.
foreach(u 0.45 0.6)
  execute_process(COMMAND ${LFB} check --set liquid.superficial_velocity_m_s=${u}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0 OR NOT "${stdout}${stderr}" MATCHES "warning: .*(lid)")
    message(FATAL_ERROR "lfb check at u_sf = ${u}: no warning of the lid (${rc}):\n${stdout}")
  endif()
endforeach()
# `lfb run` gives the same warnings before it starts stepping.
execute_process(COMMAND ${LFB} run --out ${WORK}/carried --set liquid.superficial_velocity_m_s=0.6
                        --set time.duration_s=0.001
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
string(FIND "${stderr}" "lfb: warning: u_sf is at or above the terminal velocity" warned)
string(FIND "${stderr}" "lfb: t = " stepped)
if(warned EQUAL -1 OR NOT warned LESS stepped)
  message(FATAL_ERROR "lfb run at u_sf = 0.6: no warning of the lid before the run (${rc}):\n${stderr}")
endif()

# The paper's v_t and u_mf kept for other materials: 3 mm beads (drag calibration factor 0.36,
# Wen-Yu's u_mf 0.033 m/s) and a liquid 1000 times as viscous (factor 0.062, Re_t = 4.3, where
# Eqs. 13-16's turbulent fluctuations have no turbulence to come from). `lfb check` and `lfb run`
# warn (stderr) before any time is spent; the paper's case, and "auto", do not.
function(expect_warnings what expected)
  execute_process(COMMAND ${LFB} check ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout
                  ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "lfb check, ${what}: exit ${rc}\n${stderr}")
  endif()
  string(REGEX MATCHALL "lfb: warning: " found "${stderr}")
  list(LENGTH found n)
  if(NOT n EQUAL expected)
    message(FATAL_ERROR "lfb check, ${what}: ${n} warnings, expected ${expected}:\n${stderr}")
  endif()
  set(last_warnings "${stderr}" PARENT_SCOPE)
endfunction()
expect_warnings("the paper's case" 0)
expect_warnings("3 mm beads" 2 --set particles.diameter_m=0.003)
foreach(key liquid.terminal_velocity_m_s liquid.minimum_fluidization_velocity_m_s)
  string(FIND "${last_warnings}" "lfb: warning: ${key} = " at)
  if(at EQUAL -1)
    message(FATAL_ERROR "3 mm beads: no warning naming ${key}:\n${last_warnings}")
  endif()
endforeach()
expect_warnings("3 mm beads, auto" 0 --set particles.diameter_m=0.003
                --set liquid.terminal_velocity_m_s=auto --set liquid.minimum_fluidization_velocity_m_s=auto)
expect_warnings("1000 times the viscosity" 3 --set liquid.viscosity_pa_s=1.002)
if(NOT last_warnings MATCHES "warning: Re_t = 4.3: Eqs. 13-16")
  message(FATAL_ERROR "1000 times the viscosity: no warning of Eqs. 13-16:\n${last_warnings}")
endif()
execute_process(COMMAND ${LFB} run --out ${WORK}/small_beads --set particles.diameter_m=0.003
                        --set time.duration_s=0.001
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
string(FIND "${stderr}" "lfb: warning: liquid.terminal_velocity_m_s = 0.54 m/s scales" warned)
string(FIND "${stderr}" "lfb: t = " stepped)
if(NOT rc EQUAL 0 OR warned EQUAL -1 OR NOT warned LESS stepped)
  message(FATAL_ERROR "lfb run with 3 mm beads: no warning of the calibration before the run (${rc}):\n${stderr}")
endif()
execute_process(COMMAND ${LFB} run --out ${WORK}/paper_short --set time.duration_s=0.001
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
string(FIND "${stderr}" "lfb: t = " stepped)
string(SUBSTRING "${stderr}" 0 ${stepped} before_the_steps)
if(NOT rc EQUAL 0 OR stepped EQUAL -1 OR before_the_steps MATCHES "warning")
  message(FATAL_ERROR "lfb run of the paper's case warns before it runs (${rc}):\n${stderr}")
endif()

# `lfb report` of a folder that is neither a sweep nor a run (status 2, the folder named, no page
# written) and of one that does not exist (status 2).
file(MAKE_DIRECTORY ${WORK}/not_a_run)
execute_process(COMMAND ${LFB} report ${WORK}/not_a_run RESULT_VARIABLE rc ERROR_VARIABLE stderr)
if(NOT rc EQUAL 2 OR NOT stderr MATCHES "not_a_run is neither a sweep directory"
   OR EXISTS ${WORK}/not_a_run/report.html)
  message(FATAL_ERROR "lfb report of an empty folder (${rc}):\n${stderr}")
endif()
execute_process(COMMAND ${LFB} report ${WORK}/missing RESULT_VARIABLE rc ERROR_VARIABLE stderr)
if(NOT rc EQUAL 2 OR NOT stderr MATCHES "missing")
  message(FATAL_ERROR "lfb report of a missing folder (${rc}):\n${stderr}")
endif()
