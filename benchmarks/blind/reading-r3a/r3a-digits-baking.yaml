name: "r3a-digits-baking"
style: "digits"
batch: "reading-r3a"
description: >
  Baking stuff out on the table: 12 eggs in a carton, 2 mixing bowls (1 steel, 1
  ceramic), 1 whisk, 3 lemons, 1 bag of sugar. Carton at the back left, bowls in
  the middle with the steel one on the left, whisk in front of the bowls, lemons
  to the right, sugar back right.
requests:
  - text: "can you pass me an egg"
    targets: ["egg-1", "egg-2", "egg-3", "egg-4", "egg-5", "egg-6", "egg-7", "egg-8", "egg-9", "egg-10", "egg-11", "egg-12"]
  - text: "the steel bowl"
    targets: ["bowl-1"]
  - text: "a lemon"
    targets: ["lemon-1", "lemon-2", "lemon-3"]
  - text: "the sugar"
    targets: ["bag-1"]
  - text: "any bowl"
    targets: ["bowl-1", "bowl-2"]
objects:
  - id: "carton-1"
    category: "carton"
    position: [-0.350, 0.700, 0.035]
  - id: "egg-1"
    category: "egg"
    position: [-0.450, 0.680, 0.050]
    in: "carton-1"
  - id: "egg-2"
    category: "egg"
    position: [-0.410, 0.680, 0.050]
    in: "carton-1"
  - id: "egg-3"
    category: "egg"
    position: [-0.370, 0.680, 0.050]
    in: "carton-1"
  - id: "egg-4"
    category: "egg"
    position: [-0.330, 0.680, 0.050]
    in: "carton-1"
  - id: "egg-5"
    category: "egg"
    position: [-0.290, 0.680, 0.050]
    in: "carton-1"
  - id: "egg-6"
    category: "egg"
    position: [-0.250, 0.680, 0.050]
    in: "carton-1"
  - id: "egg-7"
    category: "egg"
    position: [-0.450, 0.720, 0.050]
    in: "carton-1"
  - id: "egg-8"
    category: "egg"
    position: [-0.410, 0.720, 0.050]
    in: "carton-1"
  - id: "egg-9"
    category: "egg"
    position: [-0.370, 0.720, 0.050]
    in: "carton-1"
  - id: "egg-10"
    category: "egg"
    position: [-0.330, 0.720, 0.050]
    in: "carton-1"
  - id: "egg-11"
    category: "egg"
    position: [-0.290, 0.720, 0.050]
    in: "carton-1"
  - id: "egg-12"
    category: "egg"
    position: [-0.250, 0.720, 0.050]
    in: "carton-1"
  - id: "bowl-1"
    category: "bowl"
    position: [-0.100, 0.400, 0.050]
    material: "steel"
    kind: "mixing"
  - id: "bowl-2"
    category: "bowl"
    position: [0.120, 0.400, 0.050]
    material: "ceramic"
    kind: "mixing"
  - id: "whisk-1"
    category: "whisk"
    position: [0.000, 0.180, 0.020]
  - id: "lemon-1"
    category: "lemon"
    position: [0.350, 0.380, 0.030]
  - id: "lemon-2"
    category: "lemon"
    position: [0.420, 0.440, 0.030]
  - id: "lemon-3"
    category: "lemon"
    position: [0.350, 0.500, 0.030]
  - id: "bag-1"
    category: "bag"
    position: [0.350, 0.750, 0.080]
    contents: "sugar"
