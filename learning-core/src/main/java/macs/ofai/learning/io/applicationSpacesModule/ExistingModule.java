package macs.ofai.learning.io.applicationSpacesModule;

/**
 * What a whole-module write ({@link ApplicationSpacesModuleFileWriter#writeWhole}) does where its
 * target folder already holds an ApplicationSpacesModule written by this program. Anything else at
 * the target — a folder without the module marker, a file, a symbolic link — is always refused and
 * left untouched.
 */
public enum ExistingModule {
    /** The write fails with a {@link macs.ofai.learning.io.StorageException} naming the folder; nothing is changed. */
    REFUSE,
    /**
     * The old module is kept as a dated backup beside the new one,
     * {@code <folder>.backup-<yyyyMMdd-HHmmss>} (renamed, not copied).
     */
    BACKUP,
    /** The old module is deleted once the new one is in its place. */
    REPLACE
}
