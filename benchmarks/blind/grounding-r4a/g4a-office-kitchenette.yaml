name: g4a-office-kitchenette
batch: "grounding-r4a"
description: >
  The office kitchenette counter has a box of Lipton tea bags, a jar of
  Nescafé instant coffee, a bottle of hazelnut Coffee-mate creamer, a bowl of
  sugar packets, a box of Splenda packets, a clean white mug, a red mug with
  someone's coffee in it, a dirty blue mug, a kettle of freshly boiled water, a
  pack of Oreos, a bottle of dish soap and a sponge.
requests:
  - text: any mug except the blue one
    kind: negation
    targets: [mug-1, mug-2]
  - text: somebody left theirs dirty again. give it here, I'll wash it
    kind: reference
    targets: [mug-3]
  - text: anything hazelnut-flavoured?
    kind: property
    targets: [bottle-1]
  - text: could you pass me a sweetener
    kind: category
    targets: [bowl-1, box-2]
    why: sugar and Splenda both count as sweeteners
  - text: I want to sweeten this without any calories
    kind: combined
    targets: [box-2]
  - text: tea or coffee, I just need something hot in me
    kind: alternative
    targets: [box-1, jar-1, mug-2]
    why: the tea bags and instant coffee can be made with the kettle; the red mug already holds coffee
  - text: something to do the washing-up with
    kind: use
    targets: [bottle-2, sponge-1]
  - text: are there any Oreos left?
    kind: brand
    targets: [pack-1]
objects:
  - id: box-1
    category: box
    brand: lipton
    contents: tea bags
    position: [-0.55, 0.40, 0.07]
  - id: jar-1
    category: jar
    brand: nescafé
    contents: instant coffee
    position: [-0.42, 0.42, 0.07]
  - id: bottle-1
    category: bottle
    brand: coffee-mate
    contents: creamer
    flavor: hazelnut
    position: [-0.30, 0.42, 0.09]
  - id: bowl-1
    category: bowl
    contents: sugar packets
    position: [-0.18, 0.30, 0.03]
  - id: box-2
    category: box
    brand: splenda
    contents: sweetener packets
    position: [-0.08, 0.32, 0.04]
  - id: mug-1
    category: mug
    color: white
    state: clean
    position: [0.05, 0.15, 0.05]
  - id: mug-2
    category: mug
    color: red
    contents: coffee
    position: [0.15, 0.15, 0.05]
  - id: mug-3
    category: mug
    color: blue
    state: dirty
    position: [0.50, 0.20, 0.05]
  - id: kettle-1
    category: kettle
    contents: water
    state: hot
    position: [0.25, 0.45, 0.12]
  - id: pack-1
    category: pack
    brand: oreo
    contents: cookies
    position: [0.35, 0.25, 0.03]
  - id: bottle-2
    category: bottle
    contents: dish soap
    position: [0.60, 0.40, 0.10]
  - id: sponge-1
    category: sponge
    position: [0.62, 0.30, 0.02]
