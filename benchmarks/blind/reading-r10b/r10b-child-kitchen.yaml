name: r10b-child-kitchen
batch: "reading-r10b"
style: "child"
description: >
  We did BAKING!! There is a big bowl with the mixture in it and the wooden
  spoon is in there too. There are eggs, three eggs, but one is cracked open and
  its empty its just the shell now. The flour bag fell over and flour went
  everywhere, oops. And the sprinkles, they are rainbow ones. Mummys phone is
  there with the recipe on it. And there's a cookie cutter and its a star.
requests:
  - text: an egg that isn't broken
    targets: [egg-1, egg-2]
  - text: the star
    targets: [cutter-1]
  - text: the wooden spoon
    targets: [spoon-1]
  - text: mum's phone please
    targets: [phone-1]
  - text: I want the sprinkles
    targets: [sprinkles-1]
  - text: the flour
    targets: [bag-1]
objects:
  - id: bowl-1
    category: bowl
    position: [0.0, 0.4, 0.07]
    size: big
    contents: mixture
  - id: spoon-1
    category: spoon
    position: [0.03, 0.4, 0.1]
    in: bowl-1
    material: wooden
  - id: egg-1
    category: egg
    position: [-0.3, 0.2, 0.025]
  - id: egg-2
    category: egg
    position: [-0.25, 0.2, 0.025]
  - id: egg-3
    category: egg
    position: [-0.2, 0.15, 0.015]
    state: cracked
    contents: empty
  - id: bag-1
    category: bag
    position: [0.35, 0.55, 0.05]
    contents: flour
    state: fallen over
  - id: sprinkles-1
    category: sprinkles
    position: [0.3, 0.2, 0.04]
    kind: rainbow
  - id: phone-1
    category: phone
    position: [-0.35, 0.6, 0.005]
    owner: mummy
  - id: cutter-1
    category: cookie cutter
    position: [0.1, 0.15, 0.01]
    shape: star
