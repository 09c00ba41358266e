name: r8b-chatty-prose-dining
batch: "reading-r8b"
style: "chatty-prose"
description: >
  Oh gosh, the dining table is a bit of a state, sorry about that. We had my
  sister's lot over last night and honestly nobody had the energy to clear up
  after the third bottle. The big blue serving dish is still sitting in the
  middle with a few roast potatoes left in it, four I think, which I'll
  probably eat cold later, don't tell anyone. Aunt May's gravy boat is just to
  the right of it, the good china one with the gold rim, so please be careful
  with that, she would genuinely never forgive me. Somebody left two wine
  glasses down at the far end, one of them still half full of red and the
  other one completely empty. My son's plastic cup with the dinosaurs on it is
  at the front on the left, he flat out refuses to drink from anything else at
  the moment, it's a whole phase. Then there's a little stack of three folded
  napkins on the right that I put out and nobody even touched. Oh, and the
  pepper mill, the tall wooden one, is over by the wine glasses somewhere.
requests:
  - text: could you bring me the wine glass that still has wine in it
    targets: [wine-glass-1]
  - text: a wine glass
    targets: [wine-glass-1, wine-glass-2]
  - text: grab me one of the potatoes
    targets: [potato-1, potato-2, potato-3, potato-4]
  - text: my son's cup
    targets: [cup-1]
  - text: a napkin please
    targets: [napkin-1, napkin-2, napkin-3]
  - text: Aunt May's gravy boat, carefully
    targets: [gravy-boat-1]
objects:
  - id: dish-1
    category: serving dish
    color: blue
    size: big
    position: [0.0, 0.45, 0.03]
  - id: potato-1
    category: potato
    kind: roast
    in: dish-1
    position: [-0.04, 0.44, 0.04]
  - id: potato-2
    category: potato
    kind: roast
    in: dish-1
    position: [0.0, 0.47, 0.04]
  - id: potato-3
    category: potato
    kind: roast
    in: dish-1
    position: [0.04, 0.43, 0.04]
  - id: potato-4
    category: potato
    kind: roast
    in: dish-1
    position: [0.02, 0.49, 0.04]
  - id: gravy-boat-1
    category: gravy boat
    material: china
    rim: gold
    position: [0.25, 0.45, 0.05]
  - id: wine-glass-1
    category: wine glass
    contents: red wine
    state: half full
    position: [-0.05, 0.85, 0.09]
  - id: wine-glass-2
    category: wine glass
    state: empty
    position: [0.08, 0.87, 0.09]
  - id: cup-1
    category: cup
    material: plastic
    pattern: dinosaurs
    position: [-0.4, 0.12, 0.05]
  - id: napkin-1
    category: napkin
    state: folded
    position: [0.45, 0.25, 0.003]
  - id: napkin-2
    category: napkin
    state: folded
    rests_on: napkin-1
    position: [0.45, 0.25, 0.009]
  - id: napkin-3
    category: napkin
    state: folded
    rests_on: napkin-2
    position: [0.45, 0.25, 0.015]
  - id: pepper-mill-1
    category: pepper mill
    size: tall
    material: wooden
    position: [0.18, 0.82, 0.1]
