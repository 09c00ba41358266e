name: r6a-chatty-prose-dining
batch: "reading-r6a"
style: "chatty-prose"
description: >
  Oh, the dining table is a complete disaster after Sunday lunch, I'm so sorry. Aunt Marie insisted
  on staying for coffee and then the football came on, so nobody has cleared a single thing. The
  big blue serving dish is still sitting right in the middle with about half the roast potatoes
  left in it, and just to the right of it is the gravy boat, which I'm fairly sure is nearly empty
  by now because my brother-in-law drowns everything. Up at the far end there are three wine
  glasses, two of them empty and one with a little red still in the bottom - that one's Marie's,
  she always leaves a sip, it's a whole thing with her. The bread basket is over on the left with
  two rolls left in it, and for some reason somebody dropped the pepper grinder in there as well,
  don't ask me. Oh, and Grandma's silver cake slice is lying near the front edge, on my side. I'd
  love to get that washed and put away before it vanishes again like it did at Christmas.
requests:
  - text: "could you grab me one of the empty wine glasses"
    targets: [glass-1, glass-2]
  - text: "the glass Marie was drinking from"
    targets: [glass-3]
  - text: "pass me a roll, would you"
    targets: [roll-1, roll-2]
  - text: "where did the pepper grinder end up? can I have it"
    targets: [grinder-1]
  - text: "Grandma's cake slice"
    targets: [slice-1]
  - text: "the potatoes"
    targets: [dish-1]
objects:
  - id: dish-1
    category: serving dish
    position: [0.0, 0.45, 0.03]
    color: blue
    size: big
    contents: roast potatoes
    state: half full
  - id: gravy-boat-1
    category: gravy boat
    position: [0.25, 0.45, 0.04]
    state: nearly empty
  - id: glass-1
    category: wine glass
    position: [-0.1, 0.85, 0.09]
    state: empty
  - id: glass-2
    category: wine glass
    position: [0.05, 0.87, 0.09]
    state: empty
  - id: glass-3
    category: wine glass
    position: [0.2, 0.85, 0.09]
    contents: red wine
    owner: marie
  - id: basket-1
    category: bread basket
    position: [-0.4, 0.45, 0.04]
  - id: roll-1
    category: roll
    position: [-0.42, 0.44, 0.06]
    in: basket-1
  - id: roll-2
    category: roll
    position: [-0.37, 0.47, 0.06]
    in: basket-1
  - id: grinder-1
    category: pepper grinder
    position: [-0.4, 0.49, 0.07]
    in: basket-1
  - id: slice-1
    category: cake slice
    position: [0.05, 0.1, 0.01]
    material: silver
    owner: grandma
