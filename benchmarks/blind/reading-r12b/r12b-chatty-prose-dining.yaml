name: r12b-chatty-prose-dining
batch: "reading-r12b"
style: "chatty-prose"
description: >
  Oh gosh, sorry, the dining table is still a total mess after Sunday lunch, we
  all just sort of collapsed on the sofa afterwards. My aunt Carol brought her
  big blue ceramic serving dish, the one she's weirdly proud of, and it's still
  sitting in the middle with a few roast potatoes left in it. There are three
  wine glasses dotted about, and one of them is still half full of red because
  Tom never, ever finishes a glass, I swear he just likes holding it. The gravy
  boat is right next to Carol's dish, and there's a crumpled napkin beside it
  that I'm pretending not to see. Somebody left a pair of reading glasses down at
  the far end, which will be Grandad's, he loses them about four times a day. By
  my place at the front there's the little white jug of cream from the crumble,
  and the salt and pepper shakers, the glass ones we got as a wedding present
  and never use except when people come over.
requests:
  - text: can you grab me a wine glass
    targets: [glass-1, glass-2, glass-3]
  - text: Tom's glass, the one he didn't finish
    targets: [glass-1]
  - text: take Grandad his glasses
    targets: [readers-1]
  - text: pass the cream
    targets: [jug-1]
  - text: I'll have the rest of the potatoes
    targets: [dish-1]
  - text: could you pass the salt
    targets: [salt-1]
objects:
  - id: dish-1
    category: serving dish
    position: [0.0, 0.45, 0.04]
    color: blue
    material: ceramic
    size: big
    contents: roast potatoes
  - id: glass-1
    category: wine glass
    position: [0.35, 0.4, 0.1]
    state: half full
    contents: red wine
  - id: glass-2
    category: wine glass
    position: [-0.3, 0.5, 0.1]
  - id: glass-3
    category: wine glass
    position: [0.25, 0.65, 0.1]
  - id: gravy-1
    category: gravy boat
    position: [0.18, 0.47, 0.04]
  - id: napkin-1
    category: napkin
    position: [0.28, 0.5, 0.01]
    state: crumpled
  - id: readers-1
    category: reading glasses
    position: [0.02, 0.95, 0.02]
  - id: jug-1
    category: jug
    position: [-0.1, 0.12, 0.05]
    color: white
    size: little
    contents: cream
  - id: salt-1
    category: salt shaker
    position: [0.05, 0.15, 0.04]
    material: glass
  - id: pepper-1
    category: pepper shaker
    position: [0.1, 0.15, 0.04]
    material: glass
