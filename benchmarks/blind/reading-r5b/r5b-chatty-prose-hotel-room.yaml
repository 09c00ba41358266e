name: r5b-chatty-prose-hotel-room
batch: "reading-r5b"
style: "chatty-prose"
description: >
  We checked in really late, the flight was delayed twice, so I'm afraid I just
  dumped everything on the little round table by the window and collapsed.
  Sorry it's chaos! My husband's wallet is there, the brown leather one his
  brother gave him, plus both our passports: mine is the one with the dented
  corner, and his is in a clear plastic cover because he's paranoid about it
  getting wet. There's the complimentary bottle of water the hotel left, still
  sealed, and the room key card in its little paper sleeve. I also chucked a bag
  of pretzels from the plane on there, and my earrings, the little gold hoops,
  which I took off in the taxi because they were driving me mad.
requests:
  - text: can you hand me my passport
    targets: [passport-1]
  - text: his passport, the one in the cover
    targets: [passport-2]
  - text: a passport
    targets: [passport-1, passport-2]
  - text: the water
    targets: [bottle-1]
  - text: one of my earrings
    targets: [earring-1, earring-2]
  - text: the wallet
    targets: [wallet-1]
objects:
  - {id: wallet-1, category: wallet, position: [-0.20, 0.30, 0.01], color: brown, material: leather}
  - {id: passport-1, category: passport, position: [0.00, 0.20, 0.01], state: dented}
  - {id: passport-2, category: passport, position: [0.08, 0.22, 0.01], cover: clear plastic}
  - {id: bottle-1, category: bottle, position: [0.15, 0.45, 0.11], contents: water, state: sealed}
  - {id: keycard-1, category: key card, position: [-0.10, 0.12, 0.01], sleeve: paper}
  - {id: bag-1, category: bag, position: [0.25, 0.25, 0.02], contents: pretzels}
  - {id: earring-1, category: earring, position: [-0.30, 0.10, 0.01], color: gold, kind: hoop, size: little}
  - {id: earring-2, category: earring, position: [-0.28, 0.11, 0.01], color: gold, kind: hoop, size: little}
