name: g1-kitchen-sauces-by-stove
batch: grounding-r1
description: >-
  Next to the stove: a bottle of Frank's RedHot, a jar of medium Old El Paso salsa, a bottle
  of Kikkoman soy sauce, a bottle of Bertolli olive oil, a bottle of balsamic vinegar, a jar
  of honey, a jar of chili flakes, a salt grinder and a wooden spatula.
requests:
- text: something spicy
  targets: [franks-1, salsa-1, chili-1]
  kind: property
  why: medium salsa counts as spicy for most people
- text: something sweet
  targets: [honey-1]
  kind: property
  why: balsamic is sweet-sour but most would bring the honey
- text: the soy sauce or the vinegar
  targets: [kikkoman-1, vinegar-1]
  kind: alternative
- text: something to flip the pancake
  targets: [spatula-1]
  kind: use
- text: some cooking oil
  targets: [oil-1]
  kind: category
objects:
- id: franks-1
  category: bottle
  position: [-0.465, 0.209, 0.12]
  brand: frank's redhot
  contents: hot sauce
- id: salsa-1
  category: jar
  position: [-0.317, 0.199, 0.06]
  brand: old el paso
  contents: salsa
  heat: medium
- id: kikkoman-1
  category: bottle
  position: [-0.157, 0.206, 0.12]
  brand: kikkoman
  contents: soy sauce
- id: oil-1
  category: bottle
  position: [0.012, 0.218, 0.12]
  brand: bertolli
  contents: olive oil
- id: vinegar-1
  category: bottle
  position: [0.171, 0.19, 0.12]
  contents: balsamic vinegar
- id: honey-1
  category: jar
  position: [0.316, 0.192, 0.06]
  contents: honey
- id: chili-1
  category: jar
  position: [0.489, 0.199, 0.06]
  contents: chili flakes
- id: salt-1
  category: grinder
  position: [-0.482, 0.419, 0.04]
  contents: salt
- id: spatula-1
  category: spatula
  position: [-0.331, 0.428, 0.04]
  material: wood
