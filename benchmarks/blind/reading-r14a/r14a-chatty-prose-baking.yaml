name: r14a-chatty-prose-baking
batch: "reading-r14a"
style: "chatty-prose"
description: >
  So the kitchen table is a bit of a disaster right now, sorry about that. My
  sister came over on Sunday and we did a baking marathon, and I just haven't
  had the energy to clear up since. There's the big green mixing bowl in the
  middle, which still has a couple of eggs sitting in it because in the end we
  didn't need them (she insisted we'd need more, she always does). Next to it
  is a wooden spoon that's honestly still a bit sticky. Mum's old rolling pin
  is lying across the back - please be careful with that one, she'd never
  forgive me if it went missing. Near the front there's a bag of flour, about
  half empty, tipped on its side, and yes, flour everywhere around it. Oh, and
  two mugs: the one with the cat on it is mine, and the plain blue one was my
  sister's, still full of cold tea because she forgot about it. The recipe
  book is somewhere over on the right, open, under the baking tray - I think
  we just plonked the tray straight down on top of it when it came out of the
  oven, which is probably why the page is a bit scorched.
requests:
  - text: could you grab me a mug
    targets: [mug-1, mug-2]
  - text: my mug, the cat one
    targets: [mug-1]
  - text: pass me an egg
    targets: [egg-1, egg-2]
  - text: I'd like the recipe book back
    targets: [book-1]
  - text: the flour
    targets: [bag-1]
  - text: the rolling pin, carefully
    targets: [pin-1]
objects:
  - id: bowl-1
    category: mixing bowl
    position: [0.0, 0.40, 0.07]
    color: green
    size: big
  - id: egg-1
    category: egg
    position: [-0.03, 0.40, 0.03]
    in: bowl-1
  - id: egg-2
    category: egg
    position: [0.03, 0.41, 0.03]
    in: bowl-1
  - id: spoon-1
    category: spoon
    position: [-0.18, 0.38, 0.01]
    material: wooden
    state: sticky
  - id: pin-1
    category: rolling pin
    position: [0.0, 0.68, 0.025]
    age: old
  - id: bag-1
    category: bag
    position: [-0.20, 0.15, 0.04]
    contents: flour
    state: half empty
  - id: mug-1
    category: mug
    position: [-0.40, 0.35, 0.05]
    pattern: cat
  - id: mug-2
    category: mug
    position: [-0.35, 0.50, 0.05]
    color: blue
    pattern: plain
    contents: cold tea
  - id: book-1
    category: book
    position: [0.38, 0.35, 0.015]
    kind: recipe
    state: open
  - id: tray-1
    category: baking tray
    position: [0.38, 0.35, 0.04]
    rests_on: book-1
