# The two-link arm with a flexible forearm of De Luca, Lanari, Lucibello, Panzieri and Ulivi, "Control experiments
# on a two-link robot with a flexible forearm", IEEE CDC 1990: its published modal data matched by a uniform beam
# (docs/two_link.md#the-laboratory-arm). SI units. links: the rigid upper arm, then the flexible forearm.
links:
  - length: 0.3              # l1 [m]
    inertia: 0.280           # I1 about the shoulder [kg m^2], with the shoulder's hub
    elbow_mass: 0.0          # m_e [kg], the elbow's motor and hub (the published data fold it into I1)
  - length: 0.7              # l2 [m]
    linear_density: 2.65     # rho [kg/m]
    flexural_rigidity: 2.40  # EI [N m^2]
    hub_inertia: 6.35e-4     # J_e [kg m^2], the elbow's hub
    payload_mass: 0.0        # Mp [kg]
    payload_inertia: 0.0     # Jp [kg m^2]
