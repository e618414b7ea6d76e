# An arm behind an elastic joint (docs/elastic_joint.md): the parameters of the public MATLAB project that extends
# De Luca & Di Giovanni (2001) to a rotor coupled to the hub by a torsional spring. SI units.
length: 0.7             # l [m]
linear_density: 4.0     # rho [kg/m]
flexural_rigidity: 0.6  # EI [N m^2]
hub_inertia: 0.0        # J0 [kg m^2]
payload_mass: 0.0       # Mp [kg] (the project also runs 2 kg: --payload-mass 2)
payload_inertia: 0.0    # Jp [kg m^2]
rotor_inertia: 1.0      # I_R [kg m^2]
joint_stiffness: 100.0  # k [N m/rad]
