name: g6a-coffee-station
batch: "grounding-r6a"
description: >
  A break-room coffee station: a Keurig machine, a box of Starbucks coffee
  pods, an empty white mug, a green mug of hot coffee, a bottle of hazelnut
  Coffee-mate creamer, a jar of sugar, a box of Splenda packets, a cup of
  wooden stir sticks, a box of Lipton tea bags, an electric kettle, a box of
  Dunkin' donuts and a carton of Oatly oat milk.
requests:
  - text: Anything sweet on there?
    kind: property
    targets: [jar-1, box-2, box-4, bottle-1]
    why: Sugar, Splenda, donuts and flavoured creamer are all sweet.
  - text: A sweetener that isn't sugar.
    kind: combined
    targets: [box-2]
  - text: I'll have a Lipton.
    kind: brand
    targets: [box-3]
  - text: I've got nothing to pour my coffee into.
    kind: need
    targets: [mug-1]
    why: The white mug is empty; the green one already has coffee in it.
  - text: Anything I can stir my tea with?
    kind: use
    targets: [cup-1]
  - text: Milk or creamer, I'm not fussy.
    kind: alternative
    targets: [carton-1, bottle-1]
  - text: That coffee's mine, can you pass it?
    kind: reference
    targets: [mug-2]
  - text: Anything to eat besides the donuts?
    kind: negation
    targets: []
    why: The donuts are the only food at the station.
objects:
  - id: machine-1
    category: coffee machine
    brand: keurig
    position: [-0.45, 0.5, 0.18]
  - id: box-1
    category: box
    brand: starbucks
    contents: coffee pods
    position: [-0.3, 0.45, 0.05]
  - id: mug-1
    category: mug
    color: white
    state: empty
    position: [-0.2, 0.2, 0.05]
  - id: mug-2
    category: mug
    color: green
    contents: coffee
    state: hot
    position: [-0.05, 0.18, 0.05]
  - id: bottle-1
    category: bottle
    brand: coffee-mate
    contents: creamer
    flavor: hazelnut
    position: [0.05, 0.4, 0.09]
  - id: jar-1
    category: jar
    contents: sugar
    position: [0.15, 0.35, 0.06]
  - id: box-2
    category: box
    brand: splenda
    contents: sweetener packets
    position: [0.22, 0.3, 0.03]
  - id: cup-1
    category: cup
    contents: stir sticks
    position: [0.3, 0.4, 0.05]
  - id: box-3
    category: box
    brand: lipton
    contents: tea bags
    position: [0.38, 0.45, 0.04]
  - id: kettle-1
    category: kettle
    kind: electric
    position: [0.5, 0.55, 0.12]
  - id: box-4
    category: box
    brand: dunkin'
    contents: donuts
    position: [0.4, 0.15, 0.05]
  - id: carton-1
    category: carton
    brand: oatly
    contents: oat milk
    position: [0.1, 0.55, 0.1]
