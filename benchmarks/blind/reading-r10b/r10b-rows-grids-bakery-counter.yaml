name: r10b-rows-grids-bakery-counter
batch: "reading-r10b"
style: "rows-grids"
description: >
  On the bakery counter there's a tray of six cupcakes in two rows of three.
  Front row, left to right: chocolate, chocolate, vanilla. Back row: lemon,
  strawberry, chocolate. To the right of the tray, three sweet jars stand in a
  line going back from the front edge: humbugs nearest, then gummy bears,
  then sherbet lemons at the back. An empty tip jar sits on the far left.
requests:
  - text: a chocolate cupcake please
    targets: [cupcake-1, cupcake-2, cupcake-6]
  - text: the vanilla one
    targets: [cupcake-3]
  - text: the middle cupcake in the back row
    targets: [cupcake-5]
  - text: the jar at the very back
    targets: [jar-3]
  - text: some gummy bears
    targets: [jar-2]
  - text: a lemon cupcake
    targets: [cupcake-4]
  - text: a jar
    targets: [jar-1, jar-2, jar-3, jar-4]
objects:
  - id: tray-1
    category: tray
    position: [0.0, 0.4, 0.01]
  - id: cupcake-1
    category: cupcake
    position: [-0.08, 0.35, 0.04]
    in: tray-1
    flavor: chocolate
  - id: cupcake-2
    category: cupcake
    position: [0.0, 0.35, 0.04]
    in: tray-1
    flavor: chocolate
  - id: cupcake-3
    category: cupcake
    position: [0.08, 0.35, 0.04]
    in: tray-1
    flavor: vanilla
  - id: cupcake-4
    category: cupcake
    position: [-0.08, 0.45, 0.04]
    in: tray-1
    flavor: lemon
  - id: cupcake-5
    category: cupcake
    position: [0.0, 0.45, 0.04]
    in: tray-1
    flavor: strawberry
  - id: cupcake-6
    category: cupcake
    position: [0.08, 0.45, 0.04]
    in: tray-1
    flavor: chocolate
  - id: jar-1
    category: jar
    position: [0.35, 0.15, 0.1]
    contents: humbugs
  - id: jar-2
    category: jar
    position: [0.35, 0.35, 0.1]
    contents: gummy bears
  - id: jar-3
    category: jar
    position: [0.35, 0.55, 0.1]
    contents: sherbet lemons
  - id: jar-4
    category: tip jar
    position: [-0.45, 0.3, 0.08]
    state: empty
