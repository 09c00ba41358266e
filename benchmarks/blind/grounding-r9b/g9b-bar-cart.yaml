name: g9b-bar-cart
batch: "grounding-r9b"
description: >
  A bar cart. On the top shelf are a bottle of Jameson whiskey, a bottle of
  Bombay Sapphire gin, and a bottle of Bacardi rum. There are two cans of
  Schweppes tonic water, a can of Canada Dry ginger ale, a small bowl of lime
  wedges, a jar of maraschino cherries, and an empty rocks glass. A cocktail
  shaker, a bottle opener and a bucket of ice sit at the far end.
requests:
  - text: let me have the Bombay, please
    kind: brand
    targets: [bottle-2]
  - text: a mixer, anything but the tonic
    kind: negation
    targets: [can-3]
  - text: something I can pop this beer cap off with
    kind: use
    targets: [opener-1]
  - text: pour me a bit of the brown stuff, the Irish one
    kind: combined
    targets: [bottle-1]
  - text: I'd like a garnish, a lime or a cherry
    kind: alternative
    targets: [bowl-1, jar-1]
  - text: that empty one, pass it over so I can fill it
    kind: reference
    targets: [glass-1]
  - text: something sour
    kind: property
    targets: [bowl-1]
  - text: any vodka up there
    kind: category
    targets: []
    why: whiskey, gin and rum only
objects:
  - {id: bottle-1, category: bottle, brand: jameson, contents: whiskey, position: [-0.30, 0.40, 0.15]}
  - {id: bottle-2, category: bottle, brand: bombay sapphire, contents: gin, position: [-0.15, 0.40, 0.15]}
  - {id: bottle-3, category: bottle, brand: bacardi, contents: rum, position: [0.00, 0.40, 0.15]}
  - {id: can-1, category: can, brand: schweppes, contents: tonic water, position: [-0.30, 0.15, 0.06]}
  - {id: can-2, category: can, brand: schweppes, contents: tonic water, position: [-0.22, 0.15, 0.06]}
  - {id: can-3, category: can, brand: canada dry, contents: ginger ale, position: [-0.12, 0.15, 0.06]}
  - {id: bowl-1, category: bowl, contents: lime wedges, position: [0.05, 0.15, 0.03]}
  - {id: jar-1, category: jar, contents: maraschino cherries, position: [0.15, 0.18, 0.05]}
  - {id: glass-1, category: rocks glass, state: empty, position: [0.25, 0.12, 0.04]}
  - {id: shaker-1, category: cocktail shaker, position: [0.30, 0.35, 0.10]}
  - {id: opener-1, category: bottle opener, position: [0.40, 0.15, 0.01]}
  - {id: bucket-1, category: ice bucket, contents: ice, position: [0.45, 0.35, 0.10]}
