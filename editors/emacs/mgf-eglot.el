;;; mgf-eglot.el --- MGF files with the mgfls language server through Eglot  -*- lexical-binding: t -*-
;; Load this from your init file: (load "/path/to/editors/emacs/mgf-eglot.el")
;; Needs Eglot (built in since Emacs 29; `elpa-eglot' on Debian 12's Emacs 28) and `mgfls' on
;; exec-path.
(require 'eglot)

(define-derived-mode mgf-mode prog-mode "MGF"
  "Major mode for MGF (Materials and Geometry Format) scene files."
  (setq-local comment-start "# ")
  (setq-local comment-start-skip "^[ \t]*#+[ \t]*"))

(add-to-list 'auto-mode-alist '("\\.mgf\\'" . mgf-mode))
(add-to-list 'eglot-server-programs '(mgf-mode . ("mgfls")))
(add-hook 'mgf-mode-hook #'eglot-ensure)

;; Settings for the server: Eglot answers workspace/configuration section "mgf" from this
;; (set it per project in .dir-locals.el to share it).
(setq-default eglot-workspace-configuration
              '(:mgf (:diagnostics (:debounce (:minMs 30 :maxMs 300)))))
;;; mgf-eglot.el ends here
