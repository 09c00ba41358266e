name: r6a-brands-till
batch: "reading-r6a"
style: "brands"
description: >
  Stuff at the till waiting to be rung up: two Red Bulls, one of them sugar-free, a Snickers, a bag
  of Cool Ranch Doritos, a bottle of Evian, a Kinder Egg, a pack of Wrigley's spearmint gum and
  today's Guardian.
requests:
  - text: "the sugar-free Red Bull"
    targets: [can-2]
  - text: "a Red Bull"
    targets: [can-1, can-2]
  - text: "the crisps"
    targets: [bag-1]
  - text: "the water"
    targets: [bottle-1]
  - text: "the paper"
    targets: [newspaper-1]
  - text: "something chocolatey"
    targets: [bar-1, egg-1]
  - text: "the gum"
    targets: [pack-1]
objects:
  - id: can-1
    category: can
    position: [-0.35, 0.35, 0.06]
    brand: red bull
  - id: can-2
    category: can
    position: [-0.28, 0.35, 0.06]
    brand: red bull
    kind: sugar-free
  - id: bar-1
    category: chocolate bar
    position: [-0.1, 0.25, 0.01]
    brand: snickers
  - id: bag-1
    category: bag
    position: [0.05, 0.4, 0.04]
    brand: doritos
    flavor: cool ranch
  - id: bottle-1
    category: bottle
    position: [0.2, 0.4, 0.1]
    brand: evian
  - id: egg-1
    category: chocolate egg
    position: [0.0, 0.15, 0.03]
    brand: kinder
  - id: pack-1
    category: pack
    position: [0.15, 0.15, 0.005]
    brand: "wrigley's"
    contents: gum
    flavor: spearmint
  - id: newspaper-1
    category: newspaper
    position: [0.4, 0.3, 0.005]
    title: the guardian
