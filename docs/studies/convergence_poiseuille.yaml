description: >
  The observed order of the Poiseuille start-up's velocity error (against the series of Morris,
  Fox & Zhu 1997) for the stability study's candidate configurations, at 8, 12 and 16 particles
  across (the viscous step falls as dp^2: the cost as dp^-4), to t = 0.5 s, each run timed three
  times. Reproduce: sph study docs/studies/convergence_poiseuille.yaml
scene: poiseuille
out: out/studies/convergence_poiseuille
set: [vtk=off, end_time=0.5]
curve_over: resolution
repeats: 3
errors: [velocity_error_l2.final]
sweep:
  resolution: [8, 12, 16]
  configuration:
    paper_gaussian_verlet: [kernel=gaussian]
    gaussian_delta_sph_shifting: [kernel=gaussian, density_diffusion=on, shifting=on]
    cubic_delta_sph_shifting: [kernel=cubic, density_diffusion=on, shifting=on]
    wendland_none: [kernel=wendland]
    wendland_delta_sph: [kernel=wendland, density_diffusion=on]
    wendland_delta_sph_shifting: [kernel=wendland, density_diffusion=on, shifting=on]
    wendland_leapfrog_delta_sph_shifting: [kernel=wendland, integrator=leapfrog, density_diffusion=on, shifting=on]
