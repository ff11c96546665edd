package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.io.Serial;

/**
 * The repository's database could not be opened, migrated, read or written. The message names the
 * database (never a credential) and what was being done; nothing was changed where a write failed.
 */
public class RepositoryException extends IOException {
    @Serial
    private static final long serialVersionUID = 1L;

    public RepositoryException(String message) {
        super(message);
    }

    public RepositoryException(String message, Throwable cause) {
        super(message, cause);
    }
}
