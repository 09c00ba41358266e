name: r5a-chatty-prose-kitchen
batch: "reading-r5a"
style: "chatty-prose"
description: >
  So this is my gran's kitchen table right after Sunday lunch, and honestly
  it's always a bit of a state by this point because nobody ever wants to be
  the one who clears up. Her old brown teapot is sitting in the middle, still
  warm I think, and she'd never forgive me if I broke it since it was her
  mother's. There are two teacups next to it, one with little roses painted on
  it and a plain white one that my uncle was using before he wandered off
  outside for a smoke. Somebody left a plate of biscuits near the front edge,
  mostly the boring ones now because the kids got to the chocolate ones
  first. Gran's reading glasses are lying on top of the newspaper, which she
  still buys every single day even though she says it's all bad news anyway.
  Oh, and there's a jar of marmalade with the lid off and a butter knife stuck
  in it, which drives my mum up the wall.
requests:
  - text: pass me the teapot
    targets: [teapot-1]
  - text: the cup with the roses on it
    targets: [cup-1]
  - text: could you grab a teacup
    targets: [cup-1, cup-2]
  - text: the marmalade please
    targets: [jar-1]
  - text: gran wants her glasses
    targets: [glasses-1]
  - text: hand me the newspaper
    targets: [newspaper-1]
  - text: the butter knife
    targets: [knife-1]
objects:
  - {id: teapot-1, category: teapot, position: [0.00, 0.40, 0.08], color: brown, age: old}
  - {id: cup-1, category: teacup, position: [0.18, 0.40, 0.04], pattern: roses}
  - {id: cup-2, category: teacup, position: [0.28, 0.34, 0.04], color: white, pattern: plain}
  - {id: plate-1, category: plate, position: [-0.25, 0.10, 0.01], contents: biscuits}
  - {id: newspaper-1, category: newspaper, position: [-0.35, 0.50, 0.005]}
  - {id: glasses-1, category: glasses, position: [-0.35, 0.50, 0.02], rests_on: newspaper-1, kind: reading}
  - {id: jar-1, category: jar, position: [0.38, 0.15, 0.05], contents: marmalade, state: open}
  - {id: knife-1, category: butter knife, position: [0.38, 0.15, 0.09], in: jar-1}
