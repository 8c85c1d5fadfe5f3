# Build both editions of the book with README's commands and publish them on GitHub Pages,
# side by side (the site's index forwards to the English one), as Jupyter Book 1's
# documentation describes ("GitHub Pages and Actions"). In the repository's Settings → Pages,
# set Source to "GitHub Actions". tests/test_workflows.py lints this file.
name: book

on:
  push:
    branches: [main]
  workflow_dispatch:

# one deployment at a time; a newer push waits for the one under way instead of cancelling it
concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  book:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    permissions:
      contents: read
      pages: write # to deploy to Pages
      id-token: write # to prove the deployment comes from this workflow
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - uses: actions/checkout@v5

      # the venv that `python3 -m lib.tasks book` creates uses this Python; npm, which
      # fetches the JavaScript the book serves itself, is on GitHub's Ubuntu runners
      - name: Set up Python
        uses: actions/setup-python@v6
        with:
          python-version: "3.11"
          cache: pip

      # The executed notebooks (jupyter-cache) and the fingerprint of the lib/ that made
      # them: lib.tasks drops the cache itself when lib/ has changed since.
      - name: Cache executed notebooks
        uses: actions/cache@v4
        with:
          path: |
            _build/.jupyter_cache
            _build/.lib-fingerprint
            _build/edition-zh_CN/_build/.jupyter_cache
            _build/edition-zh_CN/_build/.lib-fingerprint
          key: jupyter-book-cache-${{ hashFiles('requirements.txt', 'lib/**', 'book/**') }}
          restore-keys: jupyter-book-cache-

      - name: Build the book
        env:
          # the repository button and the Binder/Colab launch buttons point here
          BOOK_REPOSITORY: ${{ github.repository }}
          BOOK_BRANCH: ${{ github.event.repository.default_branch }}
        run: python3 -m lib.tasks book

      # the Chinese edition, _build/html-zh_CN/: every page links to its English page and back
      - name: Build the Chinese edition
        env:
          BOOK_REPOSITORY: ${{ github.repository }}
          BOOK_BRANCH: ${{ github.event.repository.default_branch }}
        run: python3 -m lib.tasks book --language zh_CN

      # _build/site/: html/ and html-zh_CN/ side by side (the links between them are relative)
      - name: Put both editions into one site
        run: .venv/bin/python -m lib.book.editions site

      - name: Upload the book
        uses: actions/upload-pages-artifact@v4
        with:
          path: _build/site

      - name: Deploy to GitHub Pages
        id: deployment
        uses: actions/deploy-pages@v4
