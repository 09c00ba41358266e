name: egg-carton
description: >
  An egg carton holds twelve white eggs in two rows of six.
requests:
  - text: give me an egg
    targets: [egg-00, egg-01, egg-02, egg-03, egg-04, egg-05, egg-10, egg-11, egg-12, egg-13, egg-14, egg-15]
objects:
  - {id: egg-00, category: egg, position: [-0.125, 0.4, 0.03], color: white, in: carton-1}
  - {id: egg-01, category: egg, position: [-0.075, 0.4, 0.03], color: white, in: carton-1}
  - {id: egg-02, category: egg, position: [-0.025, 0.4, 0.03], color: white, in: carton-1}
  - {id: egg-03, category: egg, position: [0.025, 0.4, 0.03], color: white, in: carton-1}
  - {id: egg-04, category: egg, position: [0.075, 0.4, 0.03], color: white, in: carton-1}
  - {id: egg-05, category: egg, position: [0.125, 0.4, 0.03], color: white, in: carton-1}
  - {id: egg-10, category: egg, position: [-0.125, 0.45, 0.03], color: white, in: carton-1}
  - {id: egg-11, category: egg, position: [-0.075, 0.45, 0.03], color: white, in: carton-1}
  - {id: egg-12, category: egg, position: [-0.025, 0.45, 0.03], color: white, in: carton-1}
  - {id: egg-13, category: egg, position: [0.025, 0.45, 0.03], color: white, in: carton-1}
  - {id: egg-14, category: egg, position: [0.075, 0.45, 0.03], color: white, in: carton-1}
  - {id: egg-15, category: egg, position: [0.125, 0.45, 0.03], color: white, in: carton-1}
  - {id: carton-1, category: egg carton, position: [0.0, 0.425, 0.015], color: grey}
