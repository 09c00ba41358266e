name: r4a-chatty-prose-dining
batch: "reading-r4a"
style: "chatty-prose"
description: >
  Oh, the dining table is a bit of a disaster after Sunday lunch, honestly, my
  sister-in-law stayed until nearly six and nobody had the energy to clear up.
  There are three wine glasses still out: one has a smudge of lipstick on the
  rim (that's Carol's, of course), one is still half full of red because Tom
  never finishes anything, and the third one is empty. The gravy boat is
  sitting near the middle with a bit of gravy still in it, going cold, which I
  feel quite bad about. There's the bread basket with two rolls left in it, I
  made too many again, I always do. Over by the candle, which burned right
  down to a stub, is the little silver salt cellar that was my grandmother's,
  so please be careful with that one. Oh, and somebody left a crumpled blue
  napkin at the far right end, I have no idea who.
requests:
  - text: "can you bring me Tom's glass"
    targets: [glass-2]
  - text: "a wine glass"
    targets: [glass-1, glass-2, glass-3]
  - text: "grab me one of the leftover rolls"
    targets: [roll-1, roll-2]
  - text: "grandma's salt cellar"
    targets: [saltcellar-1]
  - text: "the empty glass"
    targets: [glass-3]
  - text: "the napkin"
    targets: [napkin-1]
objects:
  - id: glass-1
    category: wine glass
    position: [-0.3, 0.5, 0.08]
    mark: lipstick
    owner: carol
  - id: glass-2
    category: wine glass
    position: [0.0, 0.55, 0.08]
    contents: red wine
    state: half full
    owner: tom
  - id: glass-3
    category: wine glass
    position: [0.25, 0.5, 0.08]
    state: empty
  - id: gravyboat-1
    category: gravy boat
    position: [0.0, 0.35, 0.04]
    contents: gravy
  - id: basket-1
    category: bread basket
    position: [-0.35, 0.3, 0.05]
  - id: roll-1
    category: roll
    position: [-0.37, 0.3, 0.06]
    in: basket-1
  - id: roll-2
    category: roll
    position: [-0.33, 0.31, 0.06]
    in: basket-1
  - id: candle-1
    category: candle
    position: [0.3, 0.3, 0.02]
    state: burned down
  - id: saltcellar-1
    category: salt cellar
    position: [0.36, 0.25, 0.02]
    color: silver
  - id: napkin-1
    category: napkin
    position: [0.58, 0.2, 0.01]
    color: blue
    state: crumpled
