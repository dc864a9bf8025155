description: >
  The observed order of the Taylor-Green vortex's errors (the L2 velocity error and the decay of
  the largest speed, against the analytic solution) for the stability study's candidate
  configurations, at 20, 40 and 80 particles across, to t = 0.5 s (the speed decays to 0.67 U),
  each run timed three times. Reproduce: sph study docs/studies/convergence_taylor_green.yaml
scene: taylor_green
out: out/studies/convergence_taylor_green
set: [vtk=off, end_time=0.5]
curve_over: resolution
repeats: 3
errors: [velocity_error_l2.final, max_speed_error.final]
sweep:
  resolution: [20, 40, 80]
  configuration:
    paper_gaussian_verlet: [kernel=gaussian]
    gaussian_delta_sph_shifting: [kernel=gaussian, density_diffusion=on, shifting=on]
    cubic_delta_sph_shifting: [kernel=cubic, density_diffusion=on, shifting=on]
    wendland_none: [kernel=wendland]
    wendland_delta_sph: [kernel=wendland, density_diffusion=on]
    wendland_delta_sph_shifting: [kernel=wendland, density_diffusion=on, shifting=on]
    wendland_leapfrog_delta_sph_shifting: [kernel=wendland, integrator=leapfrog, density_diffusion=on, shifting=on]
