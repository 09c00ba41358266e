name: r5a-non-native-music
batch: "reading-r5a"
style: "non-native"
description: >
  In the music room is table, and on it violin is lying in his case, the case
  is open. The bow is not in case, is beside. There is metronome, black one,
  and small tuner. Two books of music: one is Bach, one is for beginner, with
  yellow cover. Also small rosin and one pencil, it has no eraser anymore.
requests:
  - text: bring me the violin
    targets: [violin-1]
  - text: the Bach book
    targets: [book-1]
  - text: a music book
    targets: [book-1, book-2]
  - text: the yellow book
    targets: [book-2]
  - text: the bow please
    targets: [bow-1]
  - text: can you pass the rosin
    targets: [rosin-1]
objects:
  - {id: case-1, category: violin case, position: [-0.20, 0.40, 0.05], state: open}
  - {id: violin-1, category: violin, position: [-0.20, 0.40, 0.05], in: case-1}
  - {id: bow-1, category: bow, position: [0.10, 0.40, 0.01]}
  - {id: metronome-1, category: metronome, position: [0.40, 0.55, 0.08], color: black}
  - {id: tuner-1, category: tuner, position: [0.30, 0.20, 0.01]}
  - {id: book-1, category: book, position: [-0.40, 0.12, 0.01], kind: music, composer: bach}
  - {id: book-2, category: book, position: [-0.15, 0.12, 0.01], kind: music, level: beginner, color: yellow}
  - {id: rosin-1, category: rosin, position: [0.45, 0.25, 0.01]}
  - {id: pencil-1, category: pencil, position: [0.10, 0.12, 0.005], eraser: missing}
