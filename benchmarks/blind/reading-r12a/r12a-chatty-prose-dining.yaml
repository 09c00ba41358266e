name: r12a-chatty-prose-dining
batch: "reading-r12a"
style: "chatty-prose"
description: >
  Oh goodness, the dining table is still a bit of a state from Sunday lunch,
  I'm afraid. My sister-in-law came over with the kids and we never quite got
  round to clearing up, what with the washing up and the dog being sick on the
  rug. There's the big blue serving dish in the middle with a few roast
  potatoes still in it, four I think, which is a miracle because Tom always
  takes thirds. Grandma's gravy boat is right next to it, the white china one
  with the little chip on the spout, so please be gentle with that, it's about
  the only thing of hers I have left. Over on the left there are two wine
  glasses, one still has a drop of red in it and the other one's empty, and
  beside them the bottle of red wine, half finished, that I kept meaning to put
  the cork back in. My reading glasses somehow ended up down by the front edge,
  don't ask me how. Oh, and the kids left a little pot of crayons and a
  colouring book at the far right end, bless them.
requests:
  - text: could you bring me my reading glasses
    targets: [glasses-1]
  - text: the glass that still has wine in it
    targets: [wineglass-1]
  - text: pass me a wine glass
    targets: [wineglass-1, wineglass-2]
  - text: can I have the gravy boat
    targets: [gravyboat-1]
  - text: I'll take one of those roast potatoes
    targets: [potato-1, potato-2, potato-3, potato-4]
  - text: the crayons
    targets: [pot-1]
objects:
  - id: dish-1
    category: serving dish
    position: [0.0, 0.45, 0.03]
    color: blue
  - id: potato-1
    category: potato
    position: [-0.04, 0.43, 0.045]
    in: dish-1
    kind: roast
  - id: potato-2
    category: potato
    position: [0.02, 0.44, 0.045]
    in: dish-1
    kind: roast
  - id: potato-3
    category: potato
    position: [0.05, 0.48, 0.045]
    in: dish-1
    kind: roast
  - id: potato-4
    category: potato
    position: [-0.01, 0.49, 0.045]
    in: dish-1
    kind: roast
  - id: gravyboat-1
    category: gravy boat
    position: [0.18, 0.45, 0.04]
    color: white
    material: china
    state: chipped
  - id: wineglass-1
    category: wine glass
    position: [-0.45, 0.4, 0.09]
    contents: red wine
  - id: wineglass-2
    category: wine glass
    position: [-0.38, 0.43, 0.09]
    state: empty
  - id: bottle-1
    category: bottle
    position: [-0.5, 0.55, 0.15]
    contents: red wine
    state: half finished
  - id: glasses-1
    category: glasses
    position: [0.05, 0.06, 0.01]
    kind: reading
  - id: pot-1
    category: pot
    position: [0.52, 0.5, 0.05]
    contents: crayons
  - id: book-1
    category: colouring book
    position: [0.45, 0.4, 0.005]
