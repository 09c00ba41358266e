name: r10a-chatty-prose-dining
batch: "reading-r10a"
style: "chatty-prose"
description: >
  Oh, the dining table is a bit of a state, sorry! We had my sister and her husband over
  last night and honestly nobody had the energy to clear up before bed. Tom's wine glass is
  still on the left end where he sat, half full of red, because he switched to beer halfway
  through, typical Tom. Mine is right next to it, empty, with a lipstick smudge on the rim.
  The cake stand is in the middle with the very last slice of lemon cake on it, which I am
  quietly saving for myself, so don't tell anyone. The water jug is behind that, maybe a
  third full. Someone left a crumpled napkin by the right-hand edge and the pepper mill
  wandered over there too, no idea why. Oh, and Grandma's silver serving spoon is just in
  front of the cake stand. Please be careful with that one, it's older than I am.
requests:
  - text: could you bring me the glass that still has wine in it
    targets: [glass-1]
  - text: a wine glass
    targets: [glass-1, glass-2]
  - text: I'll have that last bit of cake after all
    targets: [cake-1]
  - text: Grandma's spoon, carefully
    targets: [spoon-1]
  - text: the cake stand
    targets: [stand-1]
  - text: pass the pepper
    targets: [mill-1]
objects:
  - id: glass-1
    category: wine glass
    position: [-0.52, 0.35, 0.1]
    state: half full
    contents: red wine
    owner: tom
  - id: glass-2
    category: wine glass
    position: [-0.42, 0.35, 0.1]
    state: empty
    mark: lipstick smudge
  - id: stand-1
    category: cake stand
    position: [0.0, 0.4, 0.08]
  - id: cake-1
    category: cake
    position: [0.0, 0.4, 0.18]
    rests_on: stand-1
    flavor: lemon
    kind: slice
  - id: jug-1
    category: jug
    position: [0.0, 0.65, 0.12]
    contents: water
    state: a third full
  - id: napkin-1
    category: napkin
    position: [0.52, 0.3, 0.02]
    state: crumpled
  - id: mill-1
    category: pepper mill
    position: [0.46, 0.42, 0.09]
  - id: spoon-1
    category: spoon
    position: [0.0, 0.22, 0.01]
    kind: serving
    material: silver
    owner: grandma
