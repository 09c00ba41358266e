name: g6a-movie-night
batch: "grounding-r6a"
description: >
  A coffee table set up for movie night: a big bowl of buttered popcorn, a TV
  remote and a Roku remote, a can of Dr Pepper, a can of Diet Coke, a glass of
  iced tea, a bag of Peanut M&M's, a box of Milk Duds, a pizza box with a few
  slices of pepperoni pizza left, a pack of paper napkins and a fleece
  blanket.
requests:
  - text: Can I get the Dr Pepper?
    kind: brand
    targets: [can-1]
  - text: I'm craving something salty.
    kind: property
    targets: [bowl-1, box-2]
    why: Buttered popcorn and pepperoni pizza are the salty things.
  - text: I'm freezing over here.
    kind: need
    targets: [blanket-1]
  - text: I want a proper soda, none of that diet stuff.
    kind: negation
    targets: [can-1]
  - text: A drink with caffeine but no sugar.
    kind: combined
    targets: [can-2]
    why: Diet Coke has caffeine and no sugar; the iced tea may be sweetened and Dr Pepper has sugar.
  - text: Beer or wine, whatever's open.
    kind: alternative
    targets: []
    why: There's no beer or wine on the table.
  - text: What do I change the channel with around here?
    kind: use
    targets: [remote-1, remote-2]
  - text: Got any chocolate?
    kind: category
    targets: [bag-1, box-1]
    why: M&M's and Milk Duds are both chocolate candy.
objects:
  - id: bowl-1
    category: bowl
    contents: popcorn
    state: buttered
    position: [0.0, 0.4, 0.07]
  - id: remote-1
    category: remote
    kind: tv remote
    position: [-0.4, 0.2, 0.01]
  - id: remote-2
    category: remote
    brand: roku
    position: [-0.33, 0.22, 0.01]
  - id: can-1
    category: can
    brand: dr pepper
    contents: soda
    position: [0.3, 0.25, 0.06]
  - id: can-2
    category: can
    brand: coca-cola
    kind: diet coke
    contents: soda
    position: [0.38, 0.25, 0.06]
  - id: glass-1
    category: glass
    contents: iced tea
    position: [0.45, 0.35, 0.07]
  - id: bag-1
    category: bag
    brand: m&m's
    contents: chocolate candy
    flavor: peanut
    position: [0.15, 0.2, 0.03]
  - id: box-1
    category: box
    brand: milk duds
    contents: chocolate candy
    position: [-0.15, 0.3, 0.03]
  - id: box-2
    category: pizza box
    contents: pepperoni pizza
    position: [-0.25, 0.5, 0.03]
  - id: pack-1
    category: pack
    contents: paper napkins
    position: [0.2, 0.5, 0.02]
  - id: blanket-1
    category: blanket
    material: fleece
    position: [0.55, 0.55, 0.05]
