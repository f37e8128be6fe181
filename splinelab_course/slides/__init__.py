"""The lessons as offline reveal.js decks (``build``) and the check that every slide fits
1280×720 in a real browser (``fit``)."""
