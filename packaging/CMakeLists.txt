# CPack packaging lands with the packaging issue.
