name: r11b-typos-scrapbook
batch: "reading-r11b"
style: "typos"
description: >
  scrapbookng stuff all over the craft tabel. theres the glue gun (still pluged in so be
  carefull!!), four sheets of paterned papper, two with polka dots and two stripy ones, a
  pair of sicssors with orange handels, a metal ruller, a jar of buttens, and a roll of pink
  ribon i think its pink anyway.
requests:
  - text: a sheet of the spotty paper
    targets: [paper-1, paper-2]
  - text: the scissors
    targets: [scissors-1]
  - text: pass me the glue gun
    targets: [gun-1]
  - text: the buttons
    targets: [jar-1]
  - text: some paper
    targets: [paper-1, paper-2, paper-3, paper-4]
  - text: the ribbon
    targets: [ribbon-1]
  - text: a striped sheet
    targets: [paper-3, paper-4]
objects:
  - {id: gun-1, category: glue gun, position: [-0.45, 0.45, 0.05], state: plugged in}
  - {id: paper-1, category: paper, position: [-0.2, 0.25, 0.001], pattern: polka dots}
  - {id: paper-2, category: paper, position: [0.0, 0.25, 0.001], pattern: polka dots}
  - {id: paper-3, category: paper, position: [0.2, 0.25, 0.001], pattern: stripes}
  - {id: paper-4, category: paper, position: [0.4, 0.25, 0.001], pattern: stripes}
  - {id: scissors-1, category: scissors, position: [0.1, 0.08, 0.01], handle: orange}
  - {id: ruler-1, category: ruler, position: [-0.1, 0.08, 0.002], material: metal}
  - {id: jar-1, category: jar, position: [0.45, 0.5, 0.06], contents: buttons}
  - {id: ribbon-1, category: ribbon, position: [0.25, 0.5, 0.02], color: pink}
