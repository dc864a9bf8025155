description: >
  The dam break's front, height and far-wall pressure against the finest run of each candidate
  configuration (Richardson's estimate of that run's own error beside), and the front against
  Martin & Moyce, at 10, 20, 40 and 80 particles across the column, over the surge (t = 0.3 s,
  T = 3.5), each run timed three times. Reproduce: sph study docs/studies/convergence_dam_break.yaml
scene: dam_break_paper
out: out/studies/convergence_dam_break
set: [vtk=off, end_time=0.3, output_interval=0.005]
curve_over: resolution
repeats: 3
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
