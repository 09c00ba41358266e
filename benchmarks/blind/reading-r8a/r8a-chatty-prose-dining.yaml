name: r8a-chatty-prose-dining
batch: "reading-r8a"
style: "chatty-prose"
description: >
  Oh, the dining table is a bit of a disaster right now, sorry about that. We had my sister and her
  lot over for Sunday lunch and honestly nobody has had the energy to clear up, least of all me.
  There's the big white serving dish in the middle with what's left of the roast potatoes, and just
  to the left of it is the gravy boat, which was my gran's, so please be gentle with it. My husband
  left his reading glasses somewhere near the salt and pepper, I think; the pepper mill is the wooden
  one and the salt is the little glass shaker. There are four wine glasses still out, two with a bit
  of red in the bottom and two empty ones the kids used for lemonade, don't ask. Oh, and down at the
  far end there's a napkin someone dropped over the corkscrew, so it's under there. There's also a
  candle that burned all the way down, which I keep meaning to throw away and never do.
requests:
  - text: could you grab me a wine glass
    targets: [wine-glass-1, wine-glass-2, wine-glass-3, wine-glass-4]
  - text: one of the empty glasses
    targets: [wine-glass-3, wine-glass-4]
  - text: I need the corkscrew
    targets: [corkscrew-1]
  - text: bring my husband his glasses
    targets: [glasses-1]
  - text: the gravy boat, carefully
    targets: [gravy-boat-1]
  - text: pass the salt
    targets: [salt-shaker-1]
objects:
  - {id: serving-dish-1, category: serving dish, position: [0.00, 0.45, 0.04], color: white, size: big, contents: roast potatoes}
  - {id: gravy-boat-1, category: gravy boat, position: [-0.25, 0.45, 0.05]}
  - {id: pepper-mill-1, category: pepper mill, position: [0.25, 0.30, 0.09], material: wooden}
  - {id: salt-shaker-1, category: salt shaker, position: [0.32, 0.30, 0.04], material: glass, size: little}
  - {id: glasses-1, category: glasses, position: [0.30, 0.20, 0.02], kind: reading}
  - {id: wine-glass-1, category: wine glass, position: [-0.45, 0.25, 0.10], contents: red wine}
  - {id: wine-glass-2, category: wine glass, position: [-0.38, 0.65, 0.10], contents: red wine}
  - {id: wine-glass-3, category: wine glass, position: [0.45, 0.55, 0.10], state: empty}
  - {id: wine-glass-4, category: wine glass, position: [0.40, 0.68, 0.10], state: empty}
  - {id: corkscrew-1, category: corkscrew, position: [0.05, 0.85, 0.015]}
  - {id: napkin-1, category: napkin, position: [0.05, 0.85, 0.035], rests_on: corkscrew-1}
  - {id: candle-1, category: candle, position: [-0.10, 0.75, 0.02], state: burned down}
