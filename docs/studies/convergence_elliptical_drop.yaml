description: >
  The observed order of the elliptical drop's semi-axis errors (against Monaghan's ODE) for the
  stability study's candidate configurations, at 10, 20, 40 and 80 particles across the radius,
  to Monaghan's t = 0.0076 s, each run timed three times.
  Reproduce: sph study docs/studies/convergence_elliptical_drop.yaml
scene: elliptical_drop
out: out/studies/convergence_elliptical_drop
set: [vtk=off]
curve_over: resolution
repeats: 3
errors: [semi_major_axis_error.final, semi_minor_axis_error.final]
sweep:
  resolution: [10, 20, 40, 80]
  configuration:
    paper_gaussian_verlet: [kernel=gaussian]
    gaussian_delta_sph_shifting: [kernel=gaussian, density_diffusion=on, shifting=on]
    cubic_delta_sph_shifting: [kernel=cubic, density_diffusion=on, shifting=on]
    wendland_none: [kernel=wendland]
    wendland_delta_sph: [kernel=wendland, density_diffusion=on]
    wendland_delta_sph_shifting: [kernel=wendland, density_diffusion=on, shifting=on]
    wendland_leapfrog_delta_sph_shifting: [kernel=wendland, integrator=leapfrog, density_diffusion=on, shifting=on]
