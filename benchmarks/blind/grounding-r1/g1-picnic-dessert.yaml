name: g1-picnic-dessert
batch: grounding-r1
description: >-
  Dessert on the picnic table: a slice of watermelon, a tub of cookie dough Ben & Jerry's
  that is starting to melt, a bag of marshmallows, a box of Hershey's milk chocolate bars,
  a pack of graham crackers, a thermos of cold lemonade, a plastic knife and a stack of paper
  plates.
requests:
- text: let's make s'mores
  targets: [marshmallows-1, hersheys-1, graham-1]
  kind: need
- text: some fruit
  targets: [watermelon-1]
  kind: category
- text: something cold
  targets: [benjerry-1, thermos-1]
  kind: property
  why: the ice cream is melting but still cold
- text: something to put my watermelon on
  targets: [plates-1]
  kind: use
- text: the Hershey's
  targets: [hersheys-1]
  kind: brand
objects:
- id: watermelon-1
  category: watermelon
  position: [-0.48, 0.182, 0.04]
  kind: slice
- id: benjerry-1
  category: tub
  position: [-0.334, 0.208, 0.04]
  brand: ben & jerry's
  contents: ice cream
  flavor: cookie dough
  state: melting
  temperature: cold
- id: marshmallows-1
  category: bag
  position: [-0.142, 0.22, 0.09]
  contents: marshmallows
- id: hersheys-1
  category: box
  position: [0.004, 0.2, 0.07]
  brand: hershey's
  contents: milk chocolate bars
- id: graham-1
  category: pack
  position: [0.145, 0.198, 0.04]
  contents: graham crackers
- id: thermos-1
  category: thermos
  position: [0.32, 0.196, 0.04]
  contents: lemonade
  temperature: cold
- id: knife-1
  category: knife
  position: [0.464, 0.197, 0.01]
  material: plastic
- id: plates-1
  category: plate
  position: [-0.462, 0.39, 0.01]
  material: paper
  state: stacked
