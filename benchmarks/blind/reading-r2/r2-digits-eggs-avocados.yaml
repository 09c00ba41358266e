name: "r2-digits-eggs-avocados"
batch: "reading-r2"
style: "digits"
description: "Kitchen counter: a dozen eggs in an open carton on the left, 2 avocados next to the carton, three loose bananas to the right of those, and a couple of onions at the back. 1 knife, front right."
requests:
  - text: "an egg"
    targets: ["egg-01", "egg-02", "egg-03", "egg-04", "egg-05", "egg-06", "egg-07", "egg-08", "egg-09", "egg-10", "egg-11", "egg-12"]
  - text: "an avocado"
    targets: ["avocado-1", "avocado-2"]
  - text: "an onion"
    targets: ["onion-1", "onion-2"]
  - text: "a lemon"
    targets: []
objects:
  - id: "carton-1"
    category: "carton"
    position: [-0.3, 0.35, 0.03]
    state: "open"
  - id: "egg-01"
    category: "egg"
    position: [-0.425, 0.325, 0.045]
    in: "carton-1"
  - id: "egg-02"
    category: "egg"
    position: [-0.375, 0.325, 0.045]
    in: "carton-1"
  - id: "egg-03"
    category: "egg"
    position: [-0.325, 0.325, 0.045]
    in: "carton-1"
  - id: "egg-04"
    category: "egg"
    position: [-0.275, 0.325, 0.045]
    in: "carton-1"
  - id: "egg-05"
    category: "egg"
    position: [-0.225, 0.325, 0.045]
    in: "carton-1"
  - id: "egg-06"
    category: "egg"
    position: [-0.175, 0.325, 0.045]
    in: "carton-1"
  - id: "egg-07"
    category: "egg"
    position: [-0.425, 0.375, 0.045]
    in: "carton-1"
  - id: "egg-08"
    category: "egg"
    position: [-0.375, 0.375, 0.045]
    in: "carton-1"
  - id: "egg-09"
    category: "egg"
    position: [-0.325, 0.375, 0.045]
    in: "carton-1"
  - id: "egg-10"
    category: "egg"
    position: [-0.275, 0.375, 0.045]
    in: "carton-1"
  - id: "egg-11"
    category: "egg"
    position: [-0.225, 0.375, 0.045]
    in: "carton-1"
  - id: "egg-12"
    category: "egg"
    position: [-0.175, 0.375, 0.045]
    in: "carton-1"
  - id: "avocado-1"
    category: "avocado"
    position: [-0.05, 0.33, 0.04]
  - id: "avocado-2"
    category: "avocado"
    position: [0.04, 0.33, 0.04]
  - id: "banana-1"
    category: "banana"
    position: [0.2, 0.3, 0.02]
  - id: "banana-2"
    category: "banana"
    position: [0.2, 0.36, 0.02]
  - id: "banana-3"
    category: "banana"
    position: [0.2, 0.42, 0.02]
  - id: "onion-1"
    category: "onion"
    position: [-0.05, 0.7, 0.04]
  - id: "onion-2"
    category: "onion"
    position: [0.05, 0.7, 0.04]
  - id: "knife-1"
    category: "knife"
    position: [0.4, 0.2, 0.01]
