package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.nio.file.Path;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The one-time import of a store of the pre-database format ({@link AffordanceStore}) into the
 * database: every behaviour's entry becomes a learning run (source {@code import <folder>}), all in
 * one transaction together with the store's SHA-256 in {@code legacy_import}, so that starting
 * again imports nothing twice and a crash during the import leaves nothing of it. The store's
 * files are left as they are.
 */
public final class RepositoryImport {

    private static final Logger LOG = LoggerFactory.getLogger(RepositoryImport.class);

    /** What an import did. */
    public record Result(boolean imported, int behaviours, String sha256) {
    }

    private RepositoryImport() {
    }

    /**
     * Imports the store in {@code folder} into {@code db} unless it was imported before.
     *
     * @throws IOException if the store cannot be read (file and record named) or the database written
     */
    public static Result importStore(Path folder, AffordanceDatabase db) throws IOException {
        String sha = AffordanceStore.digest(folder);
        if (db.wasImported(sha)) {
            LOG.info("the store in {} was imported before (SHA-256 {}): nothing to do", folder, sha);
            return new Result(false, 0, sha);
        }
        AffordanceStore.Contents contents = AffordanceStore.read(folder);
        contents.notes().forEach(n -> LOG.warn("import of {}: {}", folder, n));
        boolean done = db.importEntries(contents.entries(), folder.toString(), contents.sha256());
        if (done) {
            LOG.info("imported {} behaviours {} from the store of the pre-database format in {} (SHA-256 {})",
                    contents.entries().size(), contents.entries().keySet(), folder, contents.sha256());
        } else {
            LOG.info("the store in {} was imported before (SHA-256 {}): nothing to do", folder, contents.sha256());
        }
        return new Result(done, done ? contents.entries().size() : 0, contents.sha256());
    }
}
