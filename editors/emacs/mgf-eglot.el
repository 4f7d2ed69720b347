;;; mgf-eglot.el --- MGF files with the mgfls language server through Eglot  -*- lexical-binding: t -*-
;; Load this from your init file: (load "/path/to/editors/emacs/mgf-eglot.el")
;; Needs Eglot (built in since Emacs 29; `elpa-eglot' on Debian 12's Emacs 28) and `mgfls' on
;; exec-path.
;;
;; One server per project: Eglot's project is project.el's, the top of the version-control
;; checkout that holds the file; outside one, the nearest folder above the file with an
;; .mgflint.json (added below, for MGF buffers only). The server looks through the whole project
;; for the files that include the one being edited, so a part of a scene in a subfolder is
;; checked with the names its scene defines.
(require 'eglot)
(require 'project)

(define-derived-mode mgf-mode prog-mode "MGF"
  "Major mode for MGF (Materials and Geometry Format) scene files."
  (setq-local comment-start "# ")
  (setq-local comment-start-skip "^[ \t]*#+[ \t]*"))

(add-to-list 'auto-mode-alist '("\\.mgf\\'" . mgf-mode))
(add-to-list 'eglot-server-programs '(mgf-mode . ("mgfls")))
(add-hook 'mgf-mode-hook #'eglot-ensure)

(defun mgf-eglot-project (dir)
  "The folder with the nearest .mgflint.json above DIR, as a project, in MGF buffers."
  (when (derived-mode-p 'mgf-mode)
    (when-let ((root (locate-dominating-file dir ".mgflint.json")))
      (cons 'transient (expand-file-name root)))))
;; After project.el's own version-control search, which wins where both find a root.
(add-hook 'project-find-functions #'mgf-eglot-project 90)

;; Settings for the server: Eglot answers workspace/configuration section "mgf" from this (set
;; it per project in .dir-locals.el to share it). Added to what other servers have there, in
;; the form it is in; a section "mgf" already there, or a function, is left as it is.
(let ((conf (default-value 'eglot-workspace-configuration))
      (mgf '(:diagnostics (:debounce (:minMs 30 :maxMs 300)))))
  (cond ((functionp conf))
        ((consp (car-safe conf))        ; the alist form
         (unless (assq :mgf conf)
           (setq-default eglot-workspace-configuration (cons (cons :mgf mgf) conf))))
        ((not (plist-member conf :mgf))
         (setq-default eglot-workspace-configuration (append conf (list :mgf mgf))))))
;;; mgf-eglot.el ends here
